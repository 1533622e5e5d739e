#pragma once
#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace marlo::systems {

//        +------+
//  u --> | Gain | --> y = k .* u
//        +------+
// Element-wise gain; a scalar gain is broadcast.
class Gain final : public LeafSystem {
 public:
  Gain(std::string name, double k, int size);
  Gain(std::string name, const Eigen::VectorXd& k);

 private:
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;
  Eigen::VectorXd k_;
};

}  // namespace marlo::systems
