#pragma once
// LateralFootPlacement: the 3D robot's frontal-plane control, the part the
// planar gaits do not design (the paper's Section II: "a controller designed
// on a planar model, augmented with a lateral controller").
//
//                      +-----------------------+
//  control_state ----> |                       | ---> hip_torque [6]
//  tracker_command --> | LateralFootPlacement  |      (motor side, N m; only the two
//                      +-----------------------+       hip abduction entries are non-zero)
//
// Both hip abduction joints turn about the torso's x axis, as the torso roll
// does, so a leg's frontal angle in the world is phi = roll + q_hip. While
// walking:
//  - the stance hip holds the torso upright: its torque acts on the torso
//    with the opposite sign, so tau = kp_roll roll + kd_roll roll_rate, plus
//    the swing hip's torque, whose reaction it cancels;
//  - the swing hip places the foot (after Raibert) around the nominal sway
//    (NominalLateralSpeed): lateral offset from under its hip
//    y_n = k_velocity (v_y - v_y^nominal) (k about the capture point's
//    1/omega, omega = sqrt(g / 0.85 m) = 3.4 1/s), v_y the torso's lateral
//    velocity over the stance foot (from the stance leg's frontal angle and
//    rate), i.e. phi_sw^d = asin(y_n / L_sw); a joint-side PD tracks
//    q_hip^d = phi_sw^d - roll within the joint limits.
// In the damping and zero modes the block outputs zero: the tracker's safe
// mode then acts alone.

#include <array>

#include "systems/controllers/tracker_command.h"
#include "systems/estimators/control_state.h"
#include "systems/framework/leaf_system.h"

namespace marlo::systems {

// The nominal frontal sway of walking with each foot under its hip, from the
// linear inverted pendulum (height z, omega = sqrt(g / z)): the torso's
// lateral position over the stance foot is a cosh(omega (t - T/2)) /
// cosh(omega T / 2) with a = hip_offset, so it starts and ends a step at the
// hip offset and moves with the speed returned here, positive towards the
// swing leg's side. At t = 0 that is -a omega tanh(omega T / 2): towards the
// stance foot.
double NominalLateralSpeed(double time_in_step, double hip_offset, double height,
                           double step_duration);

struct LateralFootPlacementConfig {
  double kp_roll = 400.0;    // joint side, N m/rad
  double kd_roll = 40.0;     // N m s/rad
  double k_velocity = 0.25;  // m of foot offset per m/s of lateral velocity error
  double max_offset = 0.15;  // m, bound of the foot offset
  double kp_swing = 700.0;   // joint side, N m/rad
  double kd_swing = 60.0;    // N m s/rad
  // Fraction of the swing hip's torque the stance hip adds (its reaction on
  // the torso would roll it).
  double swing_reaction_compensation = 1.0;
  double hip_offset = 0.1831;    // m, lateral distance of each leg's plane from the torso's
  double nominal_height = 0.85;  // m, torso above the stance foot, for the nominal sway
  double step_duration = 0.35;   // s
  // Joint limits of the hip abduction (right, left), rad: the URDF's.
  std::array<double, 2> right_limits = {-0.28, 0.13};
  std::array<double, 2> left_limits = {-0.13, 0.28};
  double gear_ratio = 26.7;
  double torque_limit = 3.0;  // motor side, N m
};

class LateralFootPlacement final : public LeafSystem {
 public:
  explicit LateralFootPlacement(const LateralFootPlacementConfig& config = {},
                                std::string name = "lateral_foot_placement");

  // The law (also for tests): motor-side torques, zero but at the hips.
  Eigen::Matrix<double, 6, 1> Compute(const ControlState& state,
                                      const TrackerCommand& command) const;
  // The torso's lateral velocity over the stance foot, m/s (+y is left).
  double LateralVelocity(const ControlState& state) const;
  const LateralFootPlacementConfig& config() const { return config_; }

 private:
  void CalcTorque(const Context& context, Eigen::VectorXd* torque) const;
  LateralFootPlacementConfig config_;
};

}  // namespace marlo::systems
