#include "systems/controllers/lateral_foot_placement.h"

#include <gtest/gtest.h>

#include <cmath>

namespace marlo::systems {
namespace {

ControlState Walking(int stance) {
  ControlState s;
  s.valid = true;
  s.stance_leg = stance;
  s.stance_foot = Eigen::Vector2d(0, -0.85);
  s.swing_foot = Eigen::Vector2d(0, -0.75);
  // Mid-step: the nominal sway's lateral speed is zero there.
  s.time_in_step = 0.175;
  return s;
}

TrackerCommand Walk() {
  TrackerCommand c;
  c.mode = ControllerMode::kWalk;
  return c;
}

TEST(LateralFootPlacementTest, PortsAndTheSafeModes) {
  const LateralFootPlacement block;
  EXPECT_EQ(block.get_input_port(0).get_name(), "control_state");
  EXPECT_EQ(block.get_input_port(1).get_name(), "tracker_command");
  EXPECT_EQ(block.GetOutputPort("hip_torque").size(), kNumMotors);
  ControlState s = Walking(kRightLeg);
  s.torso_roll = 0.1;
  TrackerCommand damping;
  damping.mode = ControllerMode::kDamping;
  EXPECT_TRUE(block.Compute(s, damping).isZero());  // the tracker's safe mode acts alone
  s.valid = false;
  EXPECT_TRUE(block.Compute(s, Walk()).isZero());
}

TEST(LateralFootPlacementTest, TheStanceHipOpposesTheTorsoRoll) {
  LateralFootPlacementConfig config;
  config.swing_reaction_compensation = 0;
  const LateralFootPlacement block(config);
  for (int stance : {kRightLeg, kLeftLeg}) {
    ControlState s = Walking(stance);
    s.torso_roll = 0.05;  // rolled about +x: the hip pushes the torso back with -tau
    const auto tau = block.Compute(s, Walk());
    const int hip = stance == kRightLeg ? kRightHip : kLeftHip;
    EXPECT_NEAR(tau[hip], config.kp_roll * 0.05 / config.gear_ratio, 1e-12);
    for (int m : {kRightMotorA, kRightMotorB, kLeftMotorA, kLeftMotorB}) EXPECT_EQ(tau[m], 0.0);
  }
  // With compensation the stance hip also carries the swing hip's torque.
  const LateralFootPlacement compensating;
  ControlState s = Walking(kRightLeg);
  s.motor_position[kLeftHip] = 0.05;  // swing hip off its target
  const auto tau = compensating.Compute(s, Walk());
  EXPECT_NEAR(tau[kRightHip], tau[kLeftHip], 1e-12);
  EXPECT_LT(tau[kLeftHip], 0);
}

TEST(LateralFootPlacementTest, LateralVelocityFromTheStanceLeg) {
  const LateralFootPlacement block;
  for (int stance : {kRightLeg, kLeftLeg}) {
    ControlState s = Walking(stance);
    const int hip = stance == kRightLeg ? kRightHip : kLeftHip;
    const double y0 = stance == kRightLeg ? -0.1831 : 0.1831;
    s.torso_roll = 0.02;
    s.motor_position[hip] = 0.07;
    s.torso_roll_rate = 0.3;
    s.motor_velocity[hip] = -0.1;
    // The foot's lateral position from the torso, differentiated numerically.
    auto foot = [&](double phi) { return y0 * std::cos(phi) + 0.85 * std::sin(phi); };
    const double phi = 0.09, rate = 0.2, h = 1e-6;
    const double expected = -(foot(phi + h * rate) - foot(phi - h * rate)) / (2 * h);
    EXPECT_NEAR(block.LateralVelocity(s), expected, 1e-8);
  }
}

TEST(LateralFootPlacementTest, TheSwingFootStepsTowardsTheLateralVelocity) {
  const LateralFootPlacement block;
  for (int stance : {kRightLeg, kLeftLeg}) {
    ControlState s = Walking(stance);
    const int stance_hip = stance == kRightLeg ? kRightHip : kLeftHip;
    const int swing_hip = stance == kRightLeg ? kLeftHip : kRightHip;
    // The torso moves left (+y) over the stance foot: the stance leg's frontal
    // angle decreases.
    s.motor_velocity[stance_hip] = -0.3;
    ASSERT_GT(block.LateralVelocity(s), 0);
    const auto left = block.Compute(s, Walk());
    EXPECT_GT(left[swing_hip], 0);  // foot towards +y, for either leg
    s.motor_velocity[stance_hip] = 0.3;
    EXPECT_LT(block.Compute(s, Walk())[swing_hip], 0);
  }
}

TEST(LateralFootPlacementTest, TheNominalSwayOfFeetUnderTheHips) {
  // The linear inverted pendulum from the hip offset at t = 0 back to it at
  // T: symmetric about mid-step, towards the stance foot first.
  const double a = 0.1831, z = 0.85, T = 0.35, omega = std::sqrt(9.81 / z);
  EXPECT_NEAR(NominalLateralSpeed(0.5 * T, a, z, T), 0.0, 1e-15);
  EXPECT_NEAR(NominalLateralSpeed(0, a, z, T), -a * omega * std::tanh(omega * T / 2), 1e-12);
  EXPECT_NEAR(NominalLateralSpeed(T, a, z, T), -NominalLateralSpeed(0, a, z, T), 1e-12);
  // Swing-side speed at the step's end equal to the nominal: no offset.
  const LateralFootPlacement block;
  ControlState s = Walking(kRightLeg);
  s.time_in_step = T;
  const double target = NominalLateralSpeed(T, a, z, T);  // +y on right stance
  // The stance hip's rate that gives this lateral speed (phi = 0, roll 0):
  // v = -L phi_rate.
  s.motor_velocity[kRightHip] = -target / 0.85;
  EXPECT_NEAR(block.LateralVelocity(s), target, 1e-12);
  EXPECT_NEAR(block.Compute(s, Walk())[kLeftHip], 0.0, 1e-9);
}

TEST(LateralFootPlacementTest, SaturatesAtTheMotorLimitAndTheJointLimits) {
  const LateralFootPlacementConfig config;
  const LateralFootPlacement block(config);
  ControlState s = Walking(kRightLeg);
  s.torso_roll = 1.0;
  s.motor_velocity[kRightHip] = -50;  // a huge lateral velocity
  const auto tau = block.Compute(s, Walk());
  EXPECT_LE(std::abs(tau[kRightHip]), config.torque_limit);
  EXPECT_LE(std::abs(tau[kLeftHip]), config.torque_limit);
  // At the left hip's joint limit the target is the limit: no torque beyond it.
  s = Walking(kRightLeg);
  s.motor_velocity[kRightHip] = -50;
  s.motor_position[kLeftHip] = config.left_limits[1];
  LateralFootPlacementConfig wide = config;
  wide.max_offset = 0.8;
  const LateralFootPlacement reaching(wide);
  EXPECT_NEAR(reaching.Compute(s, Walk())[kLeftHip], 0.0, 1e-12);
}

}  // namespace
}  // namespace marlo::systems
