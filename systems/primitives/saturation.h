#pragma once
#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace marlo::systems {

//        +------------+
//  u --> | Saturation | --> y = clamp(u, lower, upper)
//        +------------+
// NaN inputs pass through as NaN (a guard block decides what to do with them).
class Saturation final : public LeafSystem {
 public:
  Saturation(std::string name, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

 private:
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;
  Eigen::VectorXd lower_, upper_;
};

}  // namespace marlo::systems
