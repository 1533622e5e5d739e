#pragma once
// What the state estimator knows of the robot each control tick, in the
// paper's planar coordinates with stance/swing labelling (see
// plants/rigid/planar_rigid_model.h and gait/bezier.h for the order):
//   q = (theta torso pitch, qLA_stance, qLA_swing, qKA_stance, qKA_swing).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>

#include "systems/messages/marlo_messages.h"

namespace marlo::systems {

using PlanarCoordinates = Eigen::Matrix<double, 5, 1>;

struct ControlState {
  bool valid = false;          // false until the first sensor message, or on a fault
  std::string fault;           // why not valid (NaN in port 'sensors', stale data, ...)
  std::uint64_t sequence = 0;  // of the sensor message it was computed from
  double time = 0;             // s, the sensor message's time

  int stance_leg = kRightLeg;  // LegIndex of the stance leg
  long step_index = 0;         // increments at each detected touchdown
  double step_start_time = 0;  // s
  double time_in_step = 0;     // s

  PlanarCoordinates q = PlanarCoordinates::Zero();
  PlanarCoordinates dq = PlanarCoordinates::Zero();
  std::array<double, kNumMotors> motor_position{};  // rad, joint side (MotorIndex order)
  std::array<double, kNumMotors> motor_velocity{};  // rad/s
  // rad (3D; 0 on the planar plant); the yaw counts from the first message's.
  double torso_roll = 0, torso_yaw = 0;
  double torso_roll_rate = 0;  // rad/s
  double torso_yaw_rate = 0;   // rad/s, about the world's vertical (3D; 0 on the planar plant)

  // Sagittal foot positions relative to the hip axis (x forward, z up), m.
  Eigen::Vector2d stance_foot = Eigen::Vector2d::Zero();
  Eigen::Vector2d swing_foot = Eigen::Vector2d::Zero();
  // Forward velocity of the hip relative to the stance foot, m/s.
  double hip_velocity = 0;

  // The policy's features, fixed at the start of the step.
  double stance_leg_angle_at_start = 0;  // theta + qLA_stance after the impact, rad
  double stance_leg_rate_at_start = 0;   // rad/s
  double previous_step_speed = 0;        // average forward speed of the last step, m/s
  // False until a step has been measured (or the estimator was told the speed
  // of the walk it starts in): the policy then takes the command instead.
  bool previous_step_speed_known = false;
  // Swing-foot position relative to the old stance foot at the last touchdown
  // (x forward, z up): the step length and the step height.
  Eigen::Vector2d last_step = Eigen::Vector2d::Zero();
};

}  // namespace marlo::systems
