#include "systems/controllers/hzd_tracker.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "gait/bezier.h"
#include "plants/model/urdf_loader.h"

namespace marlo::systems {
namespace {

std::shared_ptr<const plants::PlanarRigidModel> Model() {
  static auto model = std::make_shared<const plants::PlanarRigidModel>(plants::LoadRobotDescription(
      std::filesystem::path(MARLO_SOURCE_DIR) / "models/marlo/marlo.urdf"));
  return model;
}

// A smooth made-up gait: each coordinate moves between two values.
TrackerCommand Command() {
  TrackerCommand command;
  command.mode = ControllerMode::kWalk;
  const double start[5] = {0.05, -0.25, 0.25, 1.2, 1.4};
  const double end[5] = {0.05, 0.25, -0.25, 1.2, 1.2};
  for (int j = 0; j < 5; ++j) {
    for (int k = 0; k < 6; ++k)
      command.alpha[gait::AlphaIndex(j, k)] = start[j] + (end[j] - start[j]) * k / 5.0;
  }
  return command;
}

ControlState OnTheGait(const TrackerCommand& command, double t) {
  gait::BezierGait gait;
  gait.alpha = command.alpha;
  const gait::JointSample sample = gait.Evaluate(t);
  ControlState state;
  state.valid = true;
  state.time_in_step = t;
  state.q = sample.q;
  state.dq = sample.qdot;
  return state;
}

// The output error q - q^d with the robot held at the gait's final pose at
// time t into the step (past T only the targets move) and the hip moving at
// hip_velocity.
Eigen::Vector4d ErrorAtTheFinalPose(const HzdTracker& tracker, const TrackerCommand& command,
                                    double step_duration, double t, double hip_velocity = 0) {
  ControlState state = OnTheGait(command, step_duration);
  state.time_in_step = t;
  state.hip_velocity = hip_velocity;
  Eigen::Matrix<double, 6, 1> torque;
  Eigen::Vector4d error;
  tracker.Compute(state, command, &torque, &error);
  return error;
}

// Retraction at 2 rad/s past T, nothing else that moves the targets.
HzdTrackerConfig RetractionOnly() {
  HzdTrackerConfig config;
  config.foot_placement_gain = 0;
  config.swing_extension_rate = 0;
  config.swing_retraction_rate = 2.0;
  return config;
}

TEST(HzdTrackerTest, InputOutputLinearizationRealizesTheDesiredAccelerations) {
  HzdTrackerConfig config;
  config.foot_placement_gain = 0;
  config.leg_torque_limit = 1e6;  // no saturation for the exactness check
  HzdTracker tracker(Model(), config);
  const TrackerCommand command = Command();
  const ControlState state = OnTheGait(command, 0.1);
  Eigen::Matrix<double, 6, 1> torque;
  Eigen::Vector4d error;
  tracker.Compute(state, command, &torque, &error);
  EXPECT_LT(error.cwiseAbs().maxCoeff(), 1e-12);
  plants::MotorVector u;
  u << torque[kRightMotorA], torque[kRightMotorB], torque[kLeftMotorA], torque[kLeftMotorB];
  const plants::PlanarVector ddq = Model()->Acceleration(state.q, state.dq, u);
  gait::BezierGait gait;
  gait.alpha = command.alpha;
  const gait::JointSample desired = gait.Evaluate(0.1);
  for (int j : tracker.enforced()) EXPECT_NEAR(ddq[j], desired.qddot[j], 1e-8) << "joint " << j;
  EXPECT_EQ(tracker.enforced(), (std::array<int, 4>{0, 2, 3, 4}));
}

TEST(HzdTrackerTest, OpensTheSwingKneePastTheStepDuration) {
  HzdTrackerConfig config;
  config.foot_placement_gain = 0;
  config.swing_extension_rate = 4.0;
  const HzdTracker tracker(Model(), config);
  const TrackerCommand command = Command();
  // The robot still at the gait's final pose after T: only the swing knee's
  // target moves, opening at 4 rad/s from 1.2 rad, down to knee_min.
  const auto error_at = [&](double t) {
    return ErrorAtTheFinalPose(tracker, command, config.step_duration, t);
  };
  EXPECT_LT(error_at(0.35).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::Vector4d late = error_at(0.40);
  EXPECT_NEAR(late[3], 4.0 * 0.05, 1e-12);  // swing knee: q - q^d
  EXPECT_LT(late.head<3>().cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(error_at(2.0)[3], 1.2 - config.knee_min, 1e-12);
  config.swing_extension_rate = 0;  // held, as the Bezier is
  const HzdTracker holding(Model(), config);
  EXPECT_LT(ErrorAtTheFinalPose(holding, command, config.step_duration, 0.40).cwiseAbs().maxCoeff(),
            1e-12);
}

TEST(HzdTrackerTest, RetractsTheSwingLegPastTheStepDurationAgainstTheHipMotion) {
  const HzdTrackerConfig config = RetractionOnly();
  const HzdTracker tracker(Model(), config);
  const TrackerCommand command = Command();
  const auto error_at = [&](double t, double hip_velocity) {
    return ErrorAtTheFinalPose(tracker, command, config.step_duration, t, hip_velocity);
  };
  EXPECT_LT(error_at(0.35, 0.5).cwiseAbs().maxCoeff(), 1e-12);
  // Walking forward the swing leg's target angle grows (the foot moves
  // backward): q - q^d = -2 rad/s x 0.05 s; walking backward the opposite.
  const Eigen::Vector4d forward = error_at(0.40, 0.5), backward = error_at(0.40, -0.5);
  EXPECT_NEAR(forward[1], -2.0 * 0.05, 1e-12);
  EXPECT_NEAR(backward[1], 2.0 * 0.05, 1e-12);
  for (int k : {0, 2, 3}) {
    EXPECT_LT(std::abs(forward[k]), 1e-12) << "output " << k;
    EXPECT_LT(std::abs(backward[k]), 1e-12) << "output " << k;
  }
}

TEST(HzdTrackerTest, HoldsTheSwingLegRetractionAtItsBound) {
  HzdTrackerConfig config = RetractionOnly();
  config.swing_retraction_max = 0.2;
  const HzdTracker tracker(Model(), config);
  const TrackerCommand command = Command();
  const auto error_at = [&](double t, double hip_velocity) {
    return ErrorAtTheFinalPose(tracker, command, config.step_duration, t, hip_velocity);
  };
  // Below the bound the retraction grows at the rate ...
  EXPECT_NEAR(error_at(0.40, 0.5)[1], -2.0 * 0.05, 1e-12);
  // ... and from 0.1 s past T on it stays at 0.2 rad, either way of walking.
  for (const double t : {0.45, 0.6, 1.5}) {
    EXPECT_NEAR(error_at(t, 0.5)[1], -0.2, 1e-12) << "t = " << t;
    EXPECT_NEAR(error_at(t, -0.5)[1], 0.2, 1e-12) << "t = " << t;
  }
}

TEST(HzdTrackerTest, SaturatesSwapsLegsAndDamps) {
  HzdTracker tracker(Model());
  TrackerCommand command = Command();
  ControlState state = OnTheGait(command, 0.1);
  state.q[3] += 0.5;  // a large knee error
  state.stance_leg = kLeftLeg;
  Eigen::Matrix<double, 6, 1> torque;
  Eigen::Vector4d error;
  tracker.Compute(state, command, &torque, &error);
  EXPECT_LE(torque.cwiseAbs().maxCoeff(), 5.0);
  EXPECT_NEAR(error[2], 0.5, 1e-12);
  // The left leg is the stance leg: its motors carry the knee correction.
  EXPECT_GT(std::abs(torque[kLeftMotorA]) + std::abs(torque[kLeftMotorB]), 1.0);

  command.mode = ControllerMode::kDamping;
  state.motor_velocity[kRightMotorA] = 2.0;
  tracker.Compute(state, command, &torque, &error);
  EXPECT_DOUBLE_EQ(torque[kRightMotorA], -1.0);  // 0.5 N m per rad/s
  state.valid = false;
  tracker.Compute(state, command, &torque, &error);
  EXPECT_EQ(torque.cwiseAbs().maxCoeff(), 0.0);
}

TEST(HzdTrackerTest, RejectsBadConfiguration) {
  HzdTrackerConfig config;
  config.free_joint = 7;
  EXPECT_THAT([&] { HzdTracker t(Model(), config); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("free_joint must be in 0..4, got 7")));
  config.free_joint = 0;
  config.swing_retraction_max = std::nan("");
  EXPECT_THAT([&] { HzdTracker t(Model(), config); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("swing_retraction_max >= 0, got 0.000000, 0.000000, nan")));
  config.swing_retraction_max = 0.2;
  config.swing_retraction_rate = -1;
  EXPECT_THAT([&] { HzdTracker t(Model(), config); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("swing_retraction_rate must be finite and >= 0")));
  EXPECT_THAT([] { HzdTracker t(nullptr); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                                 ::testing::HasSubstr("null rigid model")));
}

// The heading feedback (3D): the robot turned left of the heading (yaw > 0)
// steps longer with the right foot and shorter with the left, growing
// towards touchdown with the foot placement's weight, bounded, and yielding
// to a large speed error.
TEST(HzdTrackerTest, HeadingFeedbackMovesTheSwingFootBySide) {
  HzdTrackerConfig config;
  config.heading_gain = 0.5;
  config.heading_max_offset = 0.1;
  config.heading_speed_gate = 0.5;
  const HzdTracker tracker(Model(), config);
  TrackerCommand command = Command();
  command.heading = 0.0;
  ControlState state = OnTheGait(command, config.step_duration);  // s = 1: full weight
  state.torso_yaw = 0.1;
  state.stance_leg = kRightLeg;  // left swing: its angle grows (foot back), the left step shorter
  EXPECT_NEAR(tracker.HeadingOffset(state, command, 0.0), 0.05, 1e-12);
  state.stance_leg = kLeftLeg;  // right swing: the right foot further ahead
  EXPECT_NEAR(tracker.HeadingOffset(state, command, 0.0), -0.05, 1e-12);
  // Bounded, and the error wraps: 350 deg of yaw is 10 deg to the right.
  state.stance_leg = kRightLeg;
  state.torso_yaw = 1.0;
  EXPECT_NEAR(tracker.HeadingOffset(state, command, 0.0), 0.1, 1e-12);
  state.torso_yaw = 2 * M_PI - 0.1;
  EXPECT_NEAR(tracker.HeadingOffset(state, command, 0.0), -0.05, 1e-12);
  // Towards the command, not towards 0.
  command.heading = 0.3;
  state.torso_yaw = 0.3;
  EXPECT_NEAR(tracker.HeadingOffset(state, command, 0.0), 0.0, 1e-12);
  // Half way to the speed gate: half the offset; beyond it none.
  state.torso_yaw = 0.4;
  EXPECT_NEAR(tracker.HeadingOffset(state, command, 0.25), 0.025, 1e-12);
  EXPECT_NEAR(tracker.HeadingOffset(state, command, -0.6), 0.0, 1e-12);
  // Early in the step the Bernstein weight of the last two coefficients is small.
  state.time_in_step = 0.1 * config.step_duration;
  EXPECT_LT(std::abs(tracker.HeadingOffset(state, command, 0.0)), 1e-3);
}

TEST(HzdTrackerTest, HeadingFeedbackChangesTheSwingLegTargetOnly) {
  HzdTrackerConfig with;
  with.heading_gain = 0.5;
  with.foot_placement_gain = 0;
  HzdTrackerConfig without = with;
  without.heading_gain = 0;
  const TrackerCommand command = Command();
  ControlState state = OnTheGait(command, 0.3);
  state.torso_yaw = 0.2;
  Eigen::Matrix<double, 6, 1> torque;
  Eigen::Vector4d error_with, error_without;
  HzdTracker(Model(), with).Compute(state, command, &torque, &error_with);
  HzdTracker(Model(), without).Compute(state, command, &torque, &error_without);
  const HzdTracker tracker(Model(), with);
  // enforced = (theta, qLA_sw, qKA_st, qKA_sw): the swing leg angle is entry 1.
  EXPECT_NEAR(error_without[1] - error_with[1], tracker.HeadingOffset(state, command, 0.0), 1e-12);
  EXPECT_NE(tracker.HeadingOffset(state, command, 0.0), 0.0);
  EXPECT_EQ(error_with[0], error_without[0]);
  EXPECT_EQ(error_with[2], error_without[2]);
  EXPECT_EQ(error_with[3], error_without[3]);
}

TEST(HzdTrackerTest, RefusesBadHeadingGains) {
  HzdTrackerConfig config;
  config.heading_gain = std::nan("");
  EXPECT_THAT([&] { HzdTracker t(Model(), config); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("heading_gain must be finite")));
  config.heading_gain = 0.5;
  config.heading_speed_gate = 0;
  EXPECT_THAT([&] { HzdTracker t(Model(), config); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("heading_speed_gate > 0")));
}

}  // namespace
}  // namespace marlo::systems
