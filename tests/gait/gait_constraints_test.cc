#include "gait/gait_constraints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gait/gait_library.h"

namespace marlo::gait {
namespace {

// A resting two-sample "step": feet apart, a given ground force and impulse.
ConstraintMargins MarginsOf(double normal_force, const Eigen::Vector2d& impulse) {
  std::vector<StepSample> samples(3);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    samples[k].t = 0.175 * static_cast<double>(k);
    samples[k].q << 0, 0, 0, 1.5, 1.5;
    samples[k].ground_force = {0.0, normal_force};
    samples[k].swing_foot = {0.1, 0.3};
  }
  plants::ImpactResult impact;
  impact.q.setZero();
  impact.dq.setZero();
  impact.impulse = impulse;
  impact.lift_off_velocity = {0.0, 0.1};
  StepTargets targets;
  targets.speed = std::nan("");
  return EvaluateMargins(samples, impact, 0.35, targets, GaitLimits{});
}

TEST(GaitConstraintsTest, FrictionConeMarginsOfAnImpulseInsideIt) {
  const ConstraintMargins m = MarginsOf(500.0, {3.0, 10.0});
  EXPECT_NEAR(m[kMarginImpactFriction], 0.6 - 0.3, 1e-12);
  EXPECT_NEAR(m[kMarginFriction], 0.6, 1e-12);
  EXPECT_NEAR(m[kMarginNormalForce], 200.0, 1e-12);
  EXPECT_NEAR(m[kMarginImpactImpulse], 15.0 - std::hypot(3.0, 10.0), 1e-12);
}

TEST(GaitConstraintsTest, PullingForcesGiveTheMostNegativeFiniteMargin) {
  // A ground that pulls (negative normal force or impulse) holds no friction
  // cone: the margin is violated without bound, yet finite, so that the
  // failure log can store the record (JSON has no infinities).
  const ConstraintMargins m = MarginsOf(-20.0, {1.0, -2.0});
  EXPECT_EQ(m[kMarginFriction], std::numeric_limits<double>::lowest());
  EXPECT_EQ(m[kMarginImpactFriction], std::numeric_limits<double>::lowest());
  GaitRecord record;
  record.id = "perturbed/test/s0";
  record.margins = m;
  const GaitRecord back = GaitRecordFromJsonLine(GaitRecordToJsonLine(record), "line 1");
  EXPECT_EQ(back.margins[kMarginImpactFriction], std::numeric_limits<double>::lowest());
}

}  // namespace
}  // namespace marlo::gait
