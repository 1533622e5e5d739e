#include "systems/controllers/gait_supervisor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gait/bezier.h"
#include "systems/analysis/simulator.h"

namespace marlo::systems {
namespace {

struct Harness {
  GaitSupervisor supervisor;
  Simulator simulator;
  explicit Harness(const GaitSupervisorConfig& config = {})
      : supervisor(config), simulator(supervisor) {
    Eigen::VectorXd alpha = Eigen::VectorXd::LinSpaced(30, 0.0, 2.9);
    supervisor.GetInputPort("alpha").FixValue(&simulator.get_mutable_context(), alpha);
  }
  TrackerCommand Tick(const ControlState& state, OperatorCommand command = {0.5, false}) {
    Context& c = simulator.get_mutable_context();
    supervisor.GetInputPort("control_state").FixValue(&c, state);
    supervisor.GetInputPort("command").FixValue(&c, command);
    const TrackerCommand now = supervisor.GetOutputPort("tracker_command").Eval<TrackerCommand>(c);
    simulator.AdvanceTo(c.get_time() + 1e-3);
    return now;
  }
  SupervisorStatus Status() {
    return supervisor.GetOutputPort("supervisor_status")
        .Eval<SupervisorStatus>(simulator.get_context());
  }
};

ControlState Standing() {
  ControlState s;
  s.valid = true;
  s.q << 0.1, -0.2, 0.3, 1.2, 1.1;
  s.dq << 0.5, 1.0, -1.0, 0.2, 0.1;
  s.stance_foot = Eigen::Vector2d(0.1, -0.85);
  return s;
}

TEST(GaitSupervisorTest, ReBasesAlphaSoTheErrorStartsAtZero) {
  Harness h;
  const ControlState s = Standing();
  const TrackerCommand command = h.Tick(s);
  ASSERT_EQ(command.mode, ControllerMode::kWalk);
  gait::BezierGait gait;
  gait.alpha = command.alpha;
  const gait::JointSample start = gait.Evaluate(0.0);
  for (int j : {0, 2, 3, 4}) {
    EXPECT_NEAR(start.q[j], s.q[j], 1e-12) << j;
    EXPECT_NEAR(start.qdot[j], s.dq[j], 1e-9) << j;
  }
  // The free coordinate (stance leg angle) keeps the policy's coefficients.
  EXPECT_DOUBLE_EQ(command.alpha[gait::AlphaIndex(1, 0)], 0.6);
}

TEST(GaitSupervisorTest, LatchesAlphaPerStepAndSwitchesAtTheTouchdownTick) {
  Harness h;
  ControlState s = Standing();
  const TrackerCommand first = h.Tick(s);
  s.q[2] = 0.0;                             // mid-step the measured state moves on ...
  EXPECT_EQ(h.Tick(s).alpha, first.alpha);  // ... but the step's alpha stays
  s.step_index = 1;
  const TrackerCommand second = h.Tick(s);
  EXPECT_EQ(second.step_index, 1);  // the same tick the estimator reports it
  EXPECT_NE(second.alpha, first.alpha);
}

// The policy's status is read with its alpha, at a step's start, and kept
// for the step: what chose the gait the robot is walking.
TEST(GaitSupervisorTest, LatchesThePolicyStatusWithTheStepsAlpha) {
  Harness h;
  ControlState s = Standing();
  h.Tick(s);
  EXPECT_FALSE(h.Status().policy_fallback);  // not connected: nothing to report
  PolicyStatus policy;
  policy.clamped = true;
  policy.fallback = true;
  h.supervisor.GetInputPort("policy_status").FixValue(&h.simulator.get_mutable_context(), policy);
  h.Tick(s);  // mid-step: the step's decision stands
  EXPECT_FALSE(h.Status().policy_fallback);
  s.step_index = 1;
  h.Tick(s);
  EXPECT_TRUE(h.Status().policy_clamped);
  EXPECT_TRUE(h.Status().policy_fallback);
  policy.fallback = false;
  h.supervisor.GetInputPort("policy_status").FixValue(&h.simulator.get_mutable_context(), policy);
  h.Tick(s);
  EXPECT_TRUE(h.Status().policy_fallback);  // until the next step
  s.step_index = 2;
  h.Tick(s);
  EXPECT_FALSE(h.Status().policy_fallback);
  EXPECT_TRUE(h.Status().policy_clamped);
}

TEST(GaitSupervisorTest, FallsStopAndFaultsGoToTheSafeMode) {
  Harness h;
  ControlState s = Standing();
  EXPECT_EQ(h.Tick(s, {0.5, true}).mode, ControllerMode::kDamping);
  EXPECT_EQ(h.Status().reason, "operator stop");
  EXPECT_EQ(h.Tick(s).mode, ControllerMode::kWalk);
  ControlState bad = s;
  bad.valid = false;
  bad.fault = "stale data in port 'sensors'";
  EXPECT_EQ(h.Tick(bad).mode, ControllerMode::kDamping);
  EXPECT_EQ(h.Status().reason, "stale data in port 'sensors'");
  ControlState fallen = s;
  fallen.q[0] = 1.2;
  EXPECT_EQ(h.Tick(fallen).mode, ControllerMode::kDamping);
  EXPECT_TRUE(h.Status().fell);
  EXPECT_EQ(h.Tick(s).mode, ControllerMode::kDamping);  // a fall latches
  EXPECT_THAT(h.Status().reason, ::testing::HasSubstr("fall: torso pitch 1.2"));
}

}  // namespace
}  // namespace marlo::systems
