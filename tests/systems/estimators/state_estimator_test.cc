#include "systems/estimators/state_estimator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "gait/gait_library.h"
#include "plants/model/urdf_loader.h"
#include "plants/rigid/planar_rigid_model.h"
#include "systems/analysis/simulator.h"

namespace marlo::systems {
namespace {

using ::testing::HasSubstr;

// A sensor message for a planar configuration: torso pitch theta and, per
// leg, leg and knee angles (right first).
MarloSensorMessage Message(std::uint64_t sequence, double t, double theta, double la_r, double ka_r,
                           double la_l, double ka_l, double force_r, double force_l) {
  MarloSensorMessage m;
  m.sequence = sequence;
  m.time = t;
  m.motor_position[kRightMotorA] = la_r - ka_r / 2;
  m.motor_position[kRightMotorB] = la_r + ka_r / 2;
  m.motor_position[kLeftMotorA] = la_l - ka_l / 2;
  m.motor_position[kLeftMotorB] = la_l + ka_l / 2;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()));
  m.imu_orientation = {q.w(), q.x(), q.y(), q.z()};
  m.leg_force = {force_r, force_l};
  return m;
}

// The same with rates: q and dq in the paper's coordinates, right leg in
// stance (q's stance entries) and the left swinging.
MarloSensorMessage Message(std::uint64_t sequence, double t, const PlanarCoordinates& q,
                           const PlanarCoordinates& dq, double force_r, double force_l) {
  MarloSensorMessage m = Message(sequence, t, q[0], q[1], q[3], q[2], q[4], force_r, force_l);
  m.motor_velocity[kRightMotorA] = dq[1] - dq[3] / 2;
  m.motor_velocity[kRightMotorB] = dq[1] + dq[3] / 2;
  m.motor_velocity[kLeftMotorA] = dq[2] - dq[4] / 2;
  m.motor_velocity[kLeftMotorB] = dq[2] + dq[4] / 2;
  m.imu_angular_velocity = {0, dq[0], 0};
  return m;
}

struct Harness {
  StateEstimator estimator;
  Simulator simulator;
  explicit Harness(const StateEstimatorConfig& config = {},
                   std::shared_ptr<const plants::PlanarRigidModel> model = nullptr)
      : estimator(config, "estimator", std::move(model)), simulator(estimator) {}
  // Feeds `m` and runs the update at the next tick.
  const ControlState& Feed(const MarloSensorMessage& m) {
    Context& c = simulator.get_mutable_context();
    estimator.get_input_port(0).FixValue(&c, m);
    simulator.AdvanceTo(c.get_time() + estimator.config().period);
    return estimator.get_output_port(0).Eval<ControlState>(simulator.get_context());
  }
};

TEST(StateEstimatorTest, MapsSensorsToThePapersCoordinates) {
  Harness h;
  const ControlState& s = h.Feed(Message(1, 0.0, 0.1, -0.2, 1.2, 0.3, 1.0, 400, 10));
  ASSERT_TRUE(s.valid);
  EXPECT_EQ(s.stance_leg, kRightLeg);  // the loaded leg
  EXPECT_NEAR(s.q[0], 0.1, 1e-12);
  EXPECT_NEAR(s.q[1], -0.2, 1e-12);
  EXPECT_NEAR(s.q[2], 0.3, 1e-12);
  EXPECT_NEAR(s.q[3], 1.2, 1e-12);
  EXPECT_NEAR(s.q[4], 1.0, 1e-12);
  // Foot at leg length cos(qKA / 2) in the direction theta + qLA.
  const double length = std::cos(0.6), phi = 0.1 - 0.2;
  EXPECT_NEAR(s.stance_foot.x(), -length * std::sin(phi), 1e-12);
  EXPECT_NEAR(s.stance_foot.y(), -length * std::cos(phi), 1e-12);
  // The first message starts the first step: its features are set from it.
  EXPECT_EQ(s.step_index, 0);
  EXPECT_NEAR(s.stance_leg_angle_at_start, phi, 1e-12);
  EXPECT_FALSE(s.previous_step_speed_known);  // no step measured, none told
}

// With the rigid model, the step-start features are the rigid impact of the
// state before the foot loaded: on a library gait's pre-impact state they are
// the gait's own post-impact features.
TEST(StateEstimatorTest, StepStartFeaturesComeFromTheRigidImpactMap) {
  const auto model = std::make_shared<const plants::PlanarRigidModel>(
      plants::LoadRobotDescription(MARLO_SOURCE_DIR "/models/marlo/marlo.urdf"));
  const gait::GaitLibrary library =
      gait::LoadGaitLibrary(MARLO_SOURCE_DIR "/models/gaits/train_periodic.jsonl");
  const gait::GaitRecord* record = nullptr;
  for (const auto& r : library.records) {
    if (r.id == "periodic/v+0.400/h+0.000") record = &r;
  }
  ASSERT_NE(record, nullptr);
  // The Bezier's end: the pre-impact state (theta from its fit).
  PlanarCoordinates q, dq;
  for (int j = 0; j < 5; ++j) {
    const double c4 = record->alpha[gait::AlphaIndex(j, 4)],
                 c5 = record->alpha[gait::AlphaIndex(j, 5)];
    q[j] = c5;
    dq[j] = gait::kBezierDegree * (c5 - c4) / record->step_duration;
  }
  StateEstimatorConfig config;
  Harness with(config, model), without(config);
  std::uint64_t seq = 0;
  double t = 0;
  for (int k = 0; k < 200; ++k, t += 1e-3) {
    with.Feed(Message(++seq, t, q, dq, 500, 0));
    without.Feed(Message(seq, t, q, dq, 500, 0));
  }
  // The impact as the robot feels it: the joints jerk while the foot loads.
  PlanarCoordinates jerked = dq;
  jerked[1] -= 1.5;
  for (int k = 0; k < config.touchdown_samples; ++k, t += 1e-3) {
    with.Feed(Message(++seq, t, q, jerked, 300, 500));
    without.Feed(Message(seq, t, q, jerked, 300, 500));
  }
  const ControlState& s = with.Feed(Message(++seq, t, q, jerked, 300, 500));
  ASSERT_EQ(s.step_index, 1);
  const plants::ImpactResult impact = model->Impact(q, dq);
  EXPECT_NEAR(s.stance_leg_angle_at_start, impact.q[0] + impact.q[1], 1e-12);
  EXPECT_NEAR(s.stance_leg_rate_at_start, impact.dq[0] + impact.dq[1], 1e-12);
  // ... which are the library gait's own (up to its theta fit).
  EXPECT_NEAR(s.stance_leg_angle_at_start, record->features.stance_leg_angle, 1e-3);
  EXPECT_NEAR(s.stance_leg_rate_at_start, record->features.stance_leg_rate, 2e-2);
  // Without the model: the measured state at detection, jerk included.
  const ControlState& m = without.Feed(Message(seq, t, q, jerked, 300, 500));
  ASSERT_EQ(m.step_index, 1);
  EXPECT_GT(std::abs(m.stance_leg_rate_at_start - s.stance_leg_rate_at_start), 0.5);
}

TEST(StateEstimatorTest, RefusesAPreImpactLookBackOutOfRange) {
  StateEstimatorConfig config;
  config.pre_impact_ticks = kMaxPreImpactTicks + 1;
  EXPECT_THAT([&] { StateEstimator e(config); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("pre_impact_ticks must be in [0, 15], found 16")));
}

TEST(StateEstimatorTest, StartsWithTheSpeedItIsToldTheWalkHas) {
  StateEstimatorConfig config;
  config.initial_step_speed = 0.3;
  Harness h(config);
  const ControlState& s = h.Feed(Message(1, 0.0, 0.1, -0.2, 1.2, 0.3, 1.0, 400, 10));
  EXPECT_TRUE(s.previous_step_speed_known);
  EXPECT_EQ(s.previous_step_speed, 0.3);
  EXPECT_EQ(s.step_index, 0);
}

TEST(StateEstimatorTest, DetectsTouchdownDebouncedAndMeasuresTheStep) {
  StateEstimatorConfig config;
  config.touchdown_samples = 3;
  Harness h(config);
  std::uint64_t seq = 0;
  double t = 0;
  // Right stance, the hip moves forward over the foot; the left (swing) leg is unloaded.
  for (int k = 0; k < 200; ++k, t += 1e-3)
    h.Feed(Message(++seq, t, 0, -0.2 + 0.002 * k, 1.0, 0.1, 1.4, 500, 0));
  EXPECT_EQ(h.Feed(Message(++seq, t, 0, 0.2, 1.0, -0.2, 1.0, 500, 300)).step_index, 0);
  t += 1e-3;
  EXPECT_EQ(h.Feed(Message(++seq, t, 0, 0.2, 1.0, -0.2, 1.0, 500, 300)).step_index, 0);
  t += 1e-3;
  const ControlState& s = h.Feed(Message(++seq, t, 0, 0.2, 1.0, -0.2, 1.0, 300, 500));
  EXPECT_EQ(s.step_index, 1);
  EXPECT_TRUE(s.previous_step_speed_known);
  EXPECT_EQ(s.stance_leg, kLeftLeg);
  EXPECT_NEAR(s.time_in_step, 0.0, 1e-12);
  // The hip went from above a foot 0.2 rad ahead to 0.2 rad behind.
  const double length = std::cos(0.5);
  EXPECT_NEAR(s.previous_step_speed, 2 * length * std::sin(0.2) / t, 1e-9);
  EXPECT_NEAR(s.last_step.x(), 2 * length * std::sin(0.2), 1e-12);
  EXPECT_NEAR(s.last_step.y(), 0.0, 1e-12);
  EXPECT_NEAR(s.stance_leg_angle_at_start, -0.2, 1e-12);
}

TEST(StateEstimatorTest, NoTouchdownEarlyInTheStep) {
  Harness h;
  std::uint64_t seq = 0;
  double t = 0;
  for (int k = 0; k < 100; ++k, t += 1e-3) {
    EXPECT_EQ(h.Feed(Message(++seq, t, 0, 0, 1.0, 0, 1.0, 500, 500)).step_index, 0);
  }
}

TEST(StateEstimatorTest, NanAndStaleDataInvalidateTheEstimate) {
  Harness h;
  MarloSensorMessage m = Message(1, 0, 0, 0, 1, 0, 1, 500, 0);
  EXPECT_TRUE(h.Feed(m).valid);
  for (int k = 0; k < 25; ++k) h.Feed(m);  // the same sequence number
  const ControlState& stale = h.Feed(m);
  EXPECT_FALSE(stale.valid);
  EXPECT_THAT(stale.fault, HasSubstr("stale data in port 'sensors'"));
  m.sequence = 2;
  m.motor_position[kLeftMotorB] = std::nan("");
  const ControlState& bad = h.Feed(m);
  EXPECT_FALSE(bad.valid);
  EXPECT_THAT(bad.fault, HasSubstr("non-finite value in port 'sensors' (sequence 2)"));
}

TEST(StateEstimatorTest, RejectsBadConfiguration) {
  StateEstimatorConfig config;
  config.touchdown_samples = 0;
  EXPECT_THAT([&] { StateEstimator e(config); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("must be positive")));
}

// The heading counts from the first message's yaw; its rate is the IMU's
// rate about the world's vertical.
TEST(StateEstimatorTest, YawCountsFromTheFirstMessage) {
  Harness h;
  MarloSensorMessage m = Message(1, 0.0, 0.0, 0.1, 1.2, -0.1, 1.2, 300, 0);
  const auto at_yaw = [&](double yaw) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()));
    m.imu_orientation = {q.w(), q.x(), q.y(), q.z()};
  };
  at_yaw(3.0);
  // Body rates of a torso pitched by 0.1 rad turning at 0.5 rad/s about world z.
  m.imu_angular_velocity = {-0.5 * std::sin(0.1), 0, 0.5 * std::cos(0.1)};
  EXPECT_NEAR(h.Feed(m).torso_yaw, 0.0, 1e-12);
  m.sequence = 2;
  at_yaw(-3.0);  // 0.28 rad further left, across +-pi
  const ControlState& s = h.Feed(m);
  EXPECT_NEAR(s.torso_yaw, 2 * M_PI - 6.0, 1e-12);
  EXPECT_NEAR(s.torso_yaw_rate, 0.5, 1e-12);
  EXPECT_NEAR(s.q[0], 0.1, 1e-12);
}

}  // namespace
}  // namespace marlo::systems
