#pragma once
#include "systems/framework/leaf_system.h"

namespace marlo::apps {

//              +----------------+
//  torque ---> | DampedPendulum | ---> state (theta, theta_dot)
//              +----------------+
// m l^2 theta'' = torque - b theta' - m g l sin(theta); theta = 0 hangs down.
class DampedPendulum final : public systems::LeafSystem {
 public:
  DampedPendulum(double mass, double length, double damping);

 private:
  void DoCalcTimeDerivatives(const systems::Context& context, Eigen::VectorXd* xdot) const override;
  double mass_, length_, damping_;
};

}  // namespace marlo::apps
