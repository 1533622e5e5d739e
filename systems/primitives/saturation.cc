#include "systems/primitives/saturation.h"

#include <stdexcept>

namespace marlo::systems {

Saturation::Saturation(std::string name, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper)
    : LeafSystem(std::move(name)), lower_(lower), upper_(upper) {
  if (lower.size() != upper.size()) {
    throw std::invalid_argument("Saturation '" + get_name() + "': lower has size " +
                                std::to_string(lower.size()) + ", upper has size " +
                                std::to_string(upper.size()));
  }
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    if (!(lower[i] <= upper[i])) {
      throw std::invalid_argument("Saturation '" + get_name() + "': element " + std::to_string(i) +
                                  " has lower " + std::to_string(lower[i]) + " above upper " +
                                  std::to_string(upper[i]));
    }
  }
  const int n = static_cast<int>(lower.size());
  DeclareVectorInputPort("u", n);
  DeclareVectorOutputPort("y", n, &Saturation::CalcOutput, DirectFeedthrough::From({"u"}));
}

void Saturation::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  const Eigen::VectorXd& u = get_input_port(0).Eval(context);
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    (*y)[i] = u[i] < lower_[i] ? lower_[i] : (u[i] > upper_[i] ? upper_[i] : u[i]);
  }
}

}  // namespace marlo::systems
