#pragma once
#include "systems/framework/leaf_system.h"

namespace marlo::systems {

//        +---------------+
//  u --> | ZeroOrderHold | --> y = u sampled at offset + k * period
//        +---------------+
// No direct feedthrough: it breaks algebraic loops and models a sample-
// and-hold between two rates.
class ZeroOrderHold final : public LeafSystem {
 public:
  ZeroOrderHold(std::string name, double period, int size, double offset = 0);

 private:
  void Sample(const Context& context, DiscreteValues* next) const;
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;
};

}  // namespace marlo::systems
