#include "learning/mlp_least_squares.h"

#include <gtest/gtest.h>

#include <cmath>

#include "learning/mlp_regressor.h"

namespace marlo::learning {
namespace {

struct Case {
  std::vector<int> hidden;
  double weight_decay;
};

class MlpLeastSquaresTest : public ::testing::TestWithParam<Case> {};

// The solver's residuals are the network's errors (then sqrt(lambda) p), and
// its analytic Jacobian agrees with central differences of them.
TEST_P(MlpLeastSquaresTest, ResidualsAreTheNetworksErrorsAndTheJacobianMatchesDifferences) {
  MlpOptions o;
  o.hidden = GetParam().hidden;
  const MlpRegressor net({"a", "b"}, {"y0", "y1", "y2"}, o);
  Eigen::VectorXd p = Eigen::VectorXd::LinSpaced(net.num_parameters(), -0.9, 0.8);
  for (Eigen::Index k = 0; k < p.size(); k += 2) p[k] = -p[k] * 0.7;
  Eigen::MatrixXd inputs(2, 4), targets(3, 4);
  inputs << 0.3, -0.5, 0.9, 0.0, -0.2, 0.4, 0.1, -1.0;
  targets << 0.1, 0.2, -0.3, 0.4, -0.5, 0.6, 0.7, -0.8, 0.9, 1.0, -0.1, 0.0;
  const double lambda = GetParam().weight_decay;
  MlpLeastSquares problem(net.layer_sizes(), inputs, targets, lambda);

  Eigen::VectorXd r;
  Eigen::MatrixXd jacobian;
  problem.Evaluate(p, &r, &jacobian);
  const Eigen::Index data_rows = targets.size();
  ASSERT_EQ(r.size(), data_rows + (lambda > 0 ? p.size() : 0));
  ASSERT_EQ(jacobian.rows(), r.size());
  ASSERT_EQ(jacobian.cols(), p.size());
  const Eigen::MatrixXd errors = net.Forward(p, inputs) - targets;
  EXPECT_LT((r.head(data_rows) - Eigen::Map<const Eigen::VectorXd>(errors.data(), data_rows))
                .cwiseAbs()
                .maxCoeff(),
            1e-14);
  if (lambda > 0) {  // |decay rows| = sqrt(lambda) |p|, in the solver's block order
    EXPECT_NEAR(r.tail(p.size()).norm(), std::sqrt(lambda) * p.norm(), 1e-12);
  }

  const double h = 1e-6;
  double worst = 0;
  for (Eigen::Index k = 0; k < p.size(); ++k) {
    Eigen::VectorXd up = p, down = p, r_up, r_down;
    up[k] += h;
    down[k] -= h;
    problem.Evaluate(up, &r_up, nullptr);
    problem.Evaluate(down, &r_down, nullptr);
    worst = std::max(worst, ((r_up - r_down) / (2 * h) - jacobian.col(k)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-8);
}

INSTANTIATE_TEST_SUITE_P(Layers, MlpLeastSquaresTest,
                         ::testing::Values(Case{{5}, 0.0}, Case{{4, 3}, 0.0}, Case{{5}, 0.01}));

TEST(MlpLeastSquaresMinimizeTest, EarlyStoppingKeepsTheBestScoreAndCountsAcceptedSteps) {
  MlpOptions o;
  o.hidden = {4};
  const MlpRegressor net({"a"}, {"y"}, o);
  Eigen::MatrixXd inputs(1, 9), targets(1, 9);
  for (int s = 0; s < 9; ++s) {
    inputs(0, s) = -1 + 0.25 * s;
    targets(0, s) = std::sin(2 * inputs(0, s));
  }
  MlpLeastSquares problem(net.layer_sizes(), inputs, targets, 0.0);
  Eigen::VectorXd start = Eigen::VectorXd::LinSpaced(net.num_parameters(), -0.8, 0.7);
  for (Eigen::Index k = 0; k < start.size(); k += 3) start[k] = -start[k];
  const auto error = [&](const Eigen::VectorXd& p) {
    return (net.Forward(p, inputs) - targets).squaredNorm();
  };
  MlpLevenbergMarquardtOptions lm;
  lm.max_iterations = 40;
  const MlpLevenbergMarquardtResult fit = problem.Minimize(start, lm, error);
  EXPECT_GT(fit.iterations, 0);
  EXPECT_LE(fit.iterations, 40);
  EXPECT_LT(fit.score, 1e-3 * error(start));
  EXPECT_DOUBLE_EQ(fit.score, error(fit.parameters));

  // A score that never improves stops after max_validation_failures steps and
  // keeps the start.
  lm.max_validation_failures = 3;
  const MlpLevenbergMarquardtResult stuck =
      problem.Minimize(start, lm, [](const Eigen::VectorXd&) { return 1.0; });
  EXPECT_EQ(stuck.iterations, 0);
  EXPECT_EQ(stuck.parameters, start);
}

}  // namespace
}  // namespace marlo::learning
