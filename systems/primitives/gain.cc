#include "systems/primitives/gain.h"

namespace marlo::systems {

Gain::Gain(std::string name, double k, int size)
    : Gain(std::move(name), Eigen::VectorXd::Constant(size, k)) {}

Gain::Gain(std::string name, const Eigen::VectorXd& k) : LeafSystem(std::move(name)), k_(k) {
  const int n = static_cast<int>(k.size());
  DeclareVectorInputPort("u", n);
  DeclareVectorOutputPort("y", n, &Gain::CalcOutput, DirectFeedthrough::From({"u"}));
}

void Gain::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  *y = k_.cwiseProduct(get_input_port(0).Eval(context));
}

}  // namespace marlo::systems
