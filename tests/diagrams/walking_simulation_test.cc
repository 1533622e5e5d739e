#include "diagrams/walking_simulation.h"

#include <gtest/gtest.h>

namespace marlo::diagrams {
namespace {

WalkingSimulationConfig Config() {
  WalkingSimulationConfig config;
  config.controller.urdf = MARLO_SOURCE_DIR "/models/marlo/marlo.urdf";
  config.controller.policy = MARLO_SOURCE_DIR "/models/gaits/train_periodic.jsonl";
  config.speed_profile = {{0.0, 0.4}};
  return config;
}

// A perturbed start moves the initial state as the perturbed transition
// gaits' starts are moved: torso pitch rate and swing-leg rate added in the
// paper's coordinates, the stance foot where it was.
TEST(WalkingSimulationTest, InitialPerturbationMovesTheStartingState) {
  const plants::MarloPose nominal = InitialWalkingPose(Config());
  WalkingSimulationConfig config = Config();
  config.initial_perturbation.d_theta_rate = 0.3;
  config.initial_perturbation.d_swing_leg_rate = 1.5;
  const plants::MarloPose perturbed = InitialWalkingPose(config);
  EXPECT_NEAR(perturbed.torso_angular_velocity.y() - nominal.torso_angular_velocity.y(), 0.3,
              1e-12);
  // The swing (left) leg angle is the mean of its two motors: both move.
  using namespace systems;
  EXPECT_NEAR(perturbed.motor_rate[kLeftMotorA] - nominal.motor_rate[kLeftMotorA], 1.5, 1e-12);
  EXPECT_NEAR(perturbed.motor_rate[kLeftMotorB] - nominal.motor_rate[kLeftMotorB], 1.5, 1e-12);
  EXPECT_NEAR(perturbed.motor_rate[kRightMotorA], nominal.motor_rate[kRightMotorA], 1e-12);
  // Turning about the pinned stance foot moves the hips forward.
  EXPECT_GT(perturbed.torso_linear_velocity.x(), nominal.torso_linear_velocity.x());
  EXPECT_EQ(perturbed.torso_position, nominal.torso_position);
}

TEST(WalkingSimulationTest, StartsOnTheNamedGait) {
  WalkingSimulationConfig standing = Config();
  standing.speed_profile = {{0.0, 0.0}};
  WalkingSimulationConfig named = Config();  // commanded 0.4 m/s
  named.initial_gait_speed = 0.0;
  const plants::MarloPose a = InitialWalkingPose(standing), b = InitialWalkingPose(named);
  EXPECT_EQ(a.torso_position, b.torso_position);
  EXPECT_EQ(a.torso_linear_velocity, b.torso_linear_velocity);
  EXPECT_EQ(a.motor_angle, b.motor_angle);
  EXPECT_NE(InitialWalkingPose(Config()).torso_linear_velocity, b.torso_linear_velocity);
}

}  // namespace
}  // namespace marlo::diagrams
