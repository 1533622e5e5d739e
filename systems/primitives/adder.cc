#include "systems/primitives/adder.h"

#include <stdexcept>

namespace marlo::systems {

Adder::Adder(std::string name, int num_inputs, int size) : LeafSystem(std::move(name)) {
  if (num_inputs < 1) {
    throw std::invalid_argument("Adder '" + get_name() + "': needs at least one input, got " +
                                std::to_string(num_inputs));
  }
  for (int i = 0; i < num_inputs; ++i) DeclareVectorInputPort("u" + std::to_string(i), size);
  DeclareVectorOutputPort("y", size, &Adder::CalcOutput);
}

void Adder::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  y->setZero();
  for (int i = 0; i < num_input_ports(); ++i) *y += get_input_port(i).Eval(context);
}

}  // namespace marlo::systems
