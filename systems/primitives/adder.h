#pragma once
#include "systems/framework/leaf_system.h"

namespace marlo::systems {

//  u0 --> +-------+
//  u1 --> | Adder | --> y = u0 + u1 + ...
//  ...    +-------+
class Adder final : public LeafSystem {
 public:
  Adder(std::string name, int num_inputs, int size);

 private:
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;
};

}  // namespace marlo::systems
