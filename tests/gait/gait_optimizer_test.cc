#include "gait/gait_optimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "gait/gait_library.h"
#include "gait/gait_verifier.h"
#include "plants/model/urdf_loader.h"

namespace marlo::gait {
namespace {

class GaitOptimizerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = std::make_unique<plants::RobotDescription>(
        plants::LoadRobotDescription(std::string(MARLO_SOURCE_DIR) + "/models/marlo/marlo.urdf"));
    model_ = std::make_unique<plants::PlanarRigidModel>(*robot_);
    optimizer_ = std::make_unique<GaitOptimizer>(*model_);
    solution_ = std::make_unique<GaitSolution>(optimizer_->SolvePeriodic(0.4, 0.05));
  }
  static void TearDownTestSuite() {
    solution_.reset();
    optimizer_.reset();
    model_.reset();
    robot_.reset();
  }
  static std::unique_ptr<plants::RobotDescription> robot_;
  static std::unique_ptr<plants::PlanarRigidModel> model_;
  static std::unique_ptr<GaitOptimizer> optimizer_;
  static std::unique_ptr<GaitSolution> solution_;
};

std::unique_ptr<plants::RobotDescription> GaitOptimizerTest::robot_;
std::unique_ptr<plants::PlanarRigidModel> GaitOptimizerTest::model_;
std::unique_ptr<GaitOptimizer> GaitOptimizerTest::optimizer_;
std::unique_ptr<GaitSolution> GaitOptimizerTest::solution_;

TEST_F(GaitOptimizerTest, ZeroDynamicsTorquesReproduceTheVirtualConstraints) {
  // The torques of the HZD step, fed to the model's forward dynamics, give
  // exactly the Bezier accelerations of the actuated coordinates and the
  // zero-dynamics acceleration of theta.
  const StepResult& step = solution_->steps.at(0);
  for (std::size_t k = 0; k < step.samples.size(); k += 7) {
    const StepSample& s = step.samples[k];
    const plants::PlanarVector ddq = model_->Acceleration(s.q, s.dq, s.u);
    EXPECT_LT((ddq - s.ddq).cwiseAbs().maxCoeff(), 1e-8) << "sample " << k;
  }
}

TEST_F(GaitOptimizerTest, SolvesAPeriodicStepUpGaitThatMeetsTableI) {
  ASSERT_TRUE(solution_->valid) << solution_->status;
  const GaitRecord& r = solution_->records.at(0);
  EXPECT_EQ(r.status, "solved");
  for (int m = 0; m < kMarginCount; ++m) EXPECT_GE(r.margins[m], 0) << kMarginNames[m];
  const StepResult& step = solution_->steps.at(0);
  const StepSample& end = step.samples.back();
  EXPECT_NEAR(end.swing_foot.x() / kStepDuration, 0.4, 1e-6);
  EXPECT_NEAR(end.swing_foot.y(), 0.05, 1e-6);
  // Periodic in the relabelled state.
  EXPECT_LT((step.impact.q - r.q0).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((step.impact.dq - r.qdot0).cwiseAbs().maxCoeff(), 1e-6);
  // The actuated Bezier sets start and end on the state.
  BezierGait g;
  g.alpha = r.alpha;
  const JointSample start = g.Evaluate(0);
  for (int i = 1; i < kJointCount; ++i) {
    EXPECT_NEAR(start.q[i], r.q0[i], 1e-12);
    EXPECT_NEAR(start.qdot[i], r.qdot0[i], 1e-9);
  }
  // Theta's set is a least-squares fit: close, not exact.
  EXPECT_GT(r.theta_fit_error, 0);
  EXPECT_LT(r.theta_fit_error, 1e-3);
  EXPECT_NEAR(r.features.stance_leg_angle, r.q0[kTheta] + r.q0[kStanceLegAngle], 1e-15);
  EXPECT_GT(r.cost, 0);
}

TEST_F(GaitOptimizerTest, IndependentVerificationPasses) {
  const GaitVerification v = VerifyGait(*model_, solution_->records.at(0));
  EXPECT_TRUE(v.passed) << v.message;
  EXPECT_LT(v.periodicity_residual, 1e-6);
  EXPECT_NEAR(v.touchdown_time, kStepDuration, 1e-6);
  EXPECT_GT(v.samples.size(), 300u);  // dense: steps of at most 1 ms
}

TEST_F(GaitOptimizerTest, VerificationCatchesATamperedGait) {
  GaitRecord r = solution_->records.at(0);
  r.alpha[AlphaIndex(kSwingKneeAngle, 3)] += 0.2;
  const GaitVerification v = VerifyGait(*model_, r);
  EXPECT_FALSE(v.passed);
  EXPECT_GT(v.periodicity_residual, 1e-6);  // verify's bound
  EXPECT_FALSE(v.message.empty());
}

TEST_F(GaitOptimizerTest, WarmStartFromANeighbourSolves) {
  const GaitSolution next = optimizer_->SolvePeriodic(0.5, 0.05, &solution_->decision);
  EXPECT_TRUE(next.valid) << next.status;
  // The decision vector rebuilt from the stored record is a usable warm start.
  const Eigen::VectorXd from_record =
      GaitOptimizer::PeriodicDecisionFromRecord(solution_->records.at(0));
  EXPECT_LT((from_record - solution_->decision).cwiseAbs().maxCoeff(), 1e-2);
}

TEST_F(GaitOptimizerTest, ImpossibleGaitIsReportedNotSolved) {
  OptimizerOptions options;
  options.max_evaluations = 40;
  const GaitOptimizer limited(*model_, options);
  // 3 m/s is a 1.05 m step: more than the legs reach.
  const GaitSolution s = limited.SolvePeriodic(3.0, 0.0);
  EXPECT_FALSE(s.valid);
  EXPECT_NE(s.status, "solved");
  EXPECT_FALSE(s.status.empty());
  for (const GaitRecord& r : s.records) EXPECT_EQ(r.status, s.status);
  EXPECT_THROW(limited.SolvePeriodic(NAN, 0.0), std::invalid_argument);
}

TEST_F(GaitOptimizerTest, TorsoPitchCostMakesTheFamilyContinuousThroughStandstill) {
  // Without the torso-pitch term the torque-optimal gaits lean onto the
  // 0.2 rad bound, one way for v < 0 and the other for v > 0: the gaits at
  // -0.1 and +0.1 m/s are far apart. With it the lean stays small and they
  // are neighbours (docs/gait-design.md, "The periodic family").
  auto gap_and_lean = [&](double weight) {
    OptimizerOptions options;
    options.torso_pitch_weight = weight;
    const GaitOptimizer optimizer(*model_, options);
    const GaitSolution back = optimizer.SolvePeriodic(-0.1, 0.0);
    const GaitSolution forth = optimizer.SolvePeriodic(0.1, 0.0, &back.decision);
    EXPECT_TRUE(back.valid) << back.status;
    EXPECT_TRUE(forth.valid) << forth.status;
    const GaitRecord& a = back.records.at(0);
    const GaitRecord& b = forth.records.at(0);
    // The torso's set (alpha[0..5]): its lean flips with the branch.
    const double gap = (a.alpha.head<6>() - b.alpha.head<6>()).cwiseAbs().maxCoeff();
    const double margin = std::min(a.margins[kMarginTorsoPitch], b.margins[kMarginTorsoPitch]);
    return std::pair{gap, margin};
  };
  const auto [gap_plain, margin_plain] = gap_and_lean(0.0);
  const auto [gap_weighted, margin_weighted] = gap_and_lean(1000.0);
  EXPECT_LT(margin_plain, 0.01);     // on the bound
  EXPECT_GT(gap_plain, 0.2);         // rad: different branches
  EXPECT_GT(margin_weighted, 0.15);  // within 3 deg of upright
  EXPECT_LT(gap_weighted, 0.02);     // rad
  std::cout << "torso set gap " << gap_plain << " -> " << gap_weighted << " rad, torso margin "
            << margin_plain << " -> " << margin_weighted << " rad\n";
}

TEST_F(GaitOptimizerTest, MultiStepRefusesAWrongSizedStart) {
  const GaitRecord& r = solution_->records.at(0);
  const StepState start{r.q0, r.qdot0};
  try {
    optimizer_->SolveMultiStep(start, start, 3, 0.0, Eigen::VectorXd::Zero(16));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "SolveMultiStep: warm start has 16 entries, expected 54");
  }
  EXPECT_THROW(optimizer_->SolveMultiStep(start, start, 0, 0.0, Eigen::VectorXd::Zero(0)),
               std::invalid_argument);
}

TEST_F(GaitOptimizerTest, TrivialTransitionFindsTheRepeatedPeriodicGaitOrBetter) {
  // 0.4 -> 0.4 m/s on flat ground, set up as the builder does: from the
  // shipped gait's stored state, warm started from its record in every step.
  // The gait repeated three times is a solution, so the optimizer must
  // converge, verify and cost no more than it.
  const GaitLibrary library =
      LoadGaitLibrary(std::string(MARLO_SOURCE_DIR) + "/models/gaits/train_periodic.jsonl");
  const GaitRecord* periodic = nullptr;
  for (const GaitRecord& r : library.records) {
    if (std::abs(r.features.commanded_speed - 0.4) < 1e-9 &&
        std::abs(r.features.terrain_height) < 1e-9) {
      periodic = &r;
    }
  }
  ASSERT_NE(periodic, nullptr);
  const StepState state{periodic->q0, periodic->qdot0};
  constexpr int kSteps = 3;
  constexpr int kStride = GaitOptimizer::kPeriodicDecisionSize;
  Eigen::VectorXd warm(kStride * kSteps);
  for (int s = 0; s < kSteps; ++s) {
    warm.segment(kStride * s, kStride) = GaitOptimizer::PeriodicDecisionFromRecord(*periodic);
  }
  const GaitSolution solution = optimizer_->SolveMultiStep(state, state, kSteps, 0.0, warm);
  ASSERT_TRUE(solution.valid) << solution.status;
  ASSERT_EQ(solution.records.size(), static_cast<std::size_t>(kSteps));
  double cost = 0;
  for (const GaitRecord& r : solution.records) {
    cost += r.cost;
    const GaitVerification v = VerifyGait(*model_, r);
    EXPECT_TRUE(v.passed) << "step " << r.step_index << ": " << v.message;
  }
  // The steps chain: each starts where the previous one's impact leaves it,
  // the last ends in the periodic gait's state.
  for (int s = 0; s + 1 < kSteps; ++s) {
    EXPECT_EQ(solution.records[s].q_end, solution.records[s + 1].q0);
    EXPECT_EQ(solution.records[s].qdot_end, solution.records[s + 1].qdot0);
  }
  EXPECT_EQ(solution.records.back().q_end, periodic->q0);
  EXPECT_EQ(solution.records.back().qdot_end, periodic->qdot0);
  // Simpson's rule on the same nodes: the repeated gait costs 3 times its own.
  EXPECT_LE(cost, kSteps * periodic->cost * (1 + 1e-9));
}

}  // namespace
}  // namespace marlo::gait
