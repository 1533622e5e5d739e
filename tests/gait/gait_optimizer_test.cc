#include "gait/gait_optimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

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

}  // namespace
}  // namespace marlo::gait
