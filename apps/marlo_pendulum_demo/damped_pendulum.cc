#include "apps/marlo_pendulum_demo/damped_pendulum.h"

#include <cmath>

namespace marlo::apps {

DampedPendulum::DampedPendulum(double mass, double length, double damping)
    : LeafSystem("pendulum"), mass_(mass), length_(length), damping_(damping) {
  DeclareVectorInputPort("torque", 1);
  DeclareContinuousState(Eigen::Vector2d(0.0, 0.0));
  DeclareVectorOutputPort("state", 2,
                          [](const systems::Context& context, Eigen::VectorXd* y) {
                            *y = context.get_continuous_state();
                          },
                          systems::DirectFeedthrough::None(), {"theta", "theta_dot"});
}

void DampedPendulum::DoCalcTimeDerivatives(const systems::Context& context,
                                           Eigen::VectorXd* xdot) const {
  const Eigen::VectorXd& x = context.get_continuous_state();
  const double torque = get_input_port(0).Eval(context)[0];
  constexpr double kGravity = 9.81;
  (*xdot)[0] = x[1];
  (*xdot)[1] = (torque - damping_ * x[1] - mass_ * kGravity * length_ * std::sin(x[0])) /
               (mass_ * length_ * length_);
}

}  // namespace marlo::apps
