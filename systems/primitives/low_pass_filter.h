#pragma once
#include "systems/framework/leaf_system.h"

namespace marlo::systems {

//        +---------------+
//  u --> | LowPassFilter | --> y = x,  tau x' = u - x
//        +---------------+
// First-order low-pass filter with continuous state (no direct feedthrough).
class LowPassFilter final : public LeafSystem {
 public:
  LowPassFilter(std::string name, double time_constant, int size);
  void SetInitialOutput(Context* context, const Eigen::VectorXd& y0) const;

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override;
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;
  double time_constant_;
};

}  // namespace marlo::systems
