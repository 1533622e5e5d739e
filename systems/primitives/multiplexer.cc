#include "systems/primitives/multiplexer.h"

#include <numeric>
#include <stdexcept>

namespace marlo::systems {

Multiplexer::Multiplexer(std::string name, std::vector<int> input_sizes,
                         std::vector<std::string> element_names)
    : LeafSystem(std::move(name)) {
  if (input_sizes.empty()) {
    throw std::invalid_argument("Multiplexer '" + get_name() + "': needs at least one input");
  }
  for (std::size_t i = 0; i < input_sizes.size(); ++i) {
    DeclareVectorInputPort("u" + std::to_string(i), input_sizes[i]);
  }
  const int total = std::accumulate(input_sizes.begin(), input_sizes.end(), 0);
  DeclareVectorOutputPort("y", total, &Multiplexer::CalcOutput, DirectFeedthrough::All(),
                          std::move(element_names));
}

void Multiplexer::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  int offset = 0;
  for (int i = 0; i < num_input_ports(); ++i) {
    const Eigen::VectorXd& u = get_input_port(i).Eval(context);
    y->segment(offset, u.size()) = u;
    offset += static_cast<int>(u.size());
  }
}

Demultiplexer::Demultiplexer(std::string name, std::vector<int> output_sizes)
    : LeafSystem(std::move(name)) {
  if (output_sizes.empty()) {
    throw std::invalid_argument("Demultiplexer '" + get_name() + "': needs at least one output");
  }
  const int total = std::accumulate(output_sizes.begin(), output_sizes.end(), 0);
  DeclareVectorInputPort("u", total);
  int offset = 0;
  for (std::size_t i = 0; i < output_sizes.size(); ++i) {
    const int size = output_sizes[i];
    DeclareVectorOutputPort(
        "y" + std::to_string(i), size,
        [this, offset, size](const Context& context, Eigen::VectorXd* y) {
          *y = get_input_port(0).Eval(context).segment(offset, size);
        },
        DirectFeedthrough::From({"u"}));
    offsets_.push_back(offset);
    offset += size;
  }
}

}  // namespace marlo::systems
