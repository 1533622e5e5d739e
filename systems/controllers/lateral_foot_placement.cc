#include "systems/controllers/lateral_foot_placement.h"

#include <algorithm>
#include <cmath>

namespace marlo::systems {
namespace {

// Leg length in the leg's own plane: hip axis to foot.
double LegLength(const Eigen::Vector2d& foot) { return std::max(foot.norm(), 0.3); }

}  // namespace

double NominalLateralSpeed(double time_in_step, double hip_offset, double height,
                           double step_duration) {
  const double omega = std::sqrt(9.81 / height);
  return hip_offset * omega * std::sinh(omega * (time_in_step - 0.5 * step_duration)) /
         std::cosh(0.5 * omega * step_duration);
}

LateralFootPlacement::LateralFootPlacement(const LateralFootPlacementConfig& config,
                                           std::string name)
    : LeafSystem(std::move(name)), config_(config) {
  DeclareAbstractInputPort<ControlState>("control_state");
  DeclareAbstractInputPort<TrackerCommand>("tracker_command");
  DeclareVectorOutputPort("hip_torque", kNumMotors, &LateralFootPlacement::CalcTorque,
                          DirectFeedthrough::All(), {kMotorNames.begin(), kMotorNames.end()});
}

double LateralFootPlacement::LateralVelocity(const ControlState& s) const {
  const bool right = s.stance_leg == kRightLeg;
  const int hip = right ? kRightHip : kLeftHip;
  const double y0 = right ? -config_.hip_offset : config_.hip_offset;
  const double phi = s.torso_roll + s.motor_position[hip];
  const double phi_rate = s.torso_roll_rate + s.motor_velocity[hip];
  const double length = LegLength(s.stance_foot);
  // The stance foot's lateral position from the torso is y0 cos phi + L sin phi;
  // the torso moves over the foot at minus its rate.
  return -(-y0 * std::sin(phi) + length * std::cos(phi)) * phi_rate;
}

Eigen::Matrix<double, 6, 1> LateralFootPlacement::Compute(const ControlState& s,
                                                          const TrackerCommand& command) const {
  Eigen::Matrix<double, 6, 1> torque = Eigen::Matrix<double, 6, 1>::Zero();
  if (!s.valid || command.mode != ControllerMode::kWalk) return torque;
  const bool right_stance = s.stance_leg == kRightLeg;
  const int stance_hip = right_stance ? kRightHip : kLeftHip;
  const int swing_hip = right_stance ? kLeftHip : kRightHip;

  const double stance = config_.kp_roll * s.torso_roll + config_.kd_roll * s.torso_roll_rate;

  // Towards the swing side is +y on right stance, -y on left stance.
  const double side = right_stance ? 1.0 : -1.0;
  const double nominal =
      side * NominalLateralSpeed(std::clamp(s.time_in_step, 0.0, config_.step_duration),
                                 config_.hip_offset, config_.nominal_height, config_.step_duration);
  const double offset = std::clamp(config_.k_velocity * (LateralVelocity(s) - nominal),
                                   -config_.max_offset, config_.max_offset);
  const double length = LegLength(s.swing_foot);
  const double phi_desired = std::asin(std::clamp(offset / length, -0.9, 0.9));
  const auto& limits = right_stance ? config_.left_limits : config_.right_limits;
  const double q_desired = std::clamp(phi_desired - s.torso_roll, limits[0], limits[1]);
  const double swing = config_.kp_swing * (q_desired - s.motor_position[swing_hip]) -
                       config_.kd_swing * s.motor_velocity[swing_hip];

  const double limit = config_.torque_limit * config_.gear_ratio;  // joint side
  const double swing_applied = std::clamp(swing, -limit, limit);
  // Both hip torques react on the torso; the stance hip also takes up the
  // swing hip's, so that the torso feels the roll law alone.
  const double stance_applied =
      std::clamp(stance + config_.swing_reaction_compensation * swing_applied, -limit, limit);
  torque[stance_hip] = stance_applied / config_.gear_ratio;
  torque[swing_hip] = swing_applied / config_.gear_ratio;
  return torque;
}

void LateralFootPlacement::CalcTorque(const Context& context, Eigen::VectorXd* torque) const {
  *torque = Compute(get_input_port(0).Eval<ControlState>(context),
                    get_input_port(1).Eval<TrackerCommand>(context));
}

}  // namespace marlo::systems
