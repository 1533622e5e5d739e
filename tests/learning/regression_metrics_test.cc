#include "learning/regression_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace marlo::learning {
namespace {

TEST(RegressionMetricsTest, RSquaredAndRmseByDefinition) {
  Eigen::MatrixXd truth(4, 2), predicted(4, 2);
  truth << 1, 5, 2, 5, 3, 5, 4, 5;
  predicted << 1.5, 5, 2, 5, 3, 5, 3.5, 5.2;
  const RegressionMetrics m = EvaluateRegression(truth, predicted);
  // Column 0: SS_res = 0.5, SS_tot = 5.
  EXPECT_NEAR(m.r2[0], 0.9, 1e-15);
  EXPECT_NEAR(m.rmse[0], std::sqrt(0.5 / 4), 1e-15);
  EXPECT_TRUE(std::isnan(m.r2[1]));  // constant truth: no R^2
  EXPECT_NEAR(m.rmse[1], 0.1, 1e-15);
  EXPECT_EQ(m.constant_outputs, 1);
  EXPECT_EQ(m.min_r2_output, 0);
  EXPECT_EQ(m.max_rmse_output, 0);
}

TEST(RegressionMetricsTest, RefusesMismatchedSizes) {
  EXPECT_THROW(EvaluateRegression(Eigen::MatrixXd(2, 2), Eigen::MatrixXd(2, 3)),
               std::invalid_argument);
}

}  // namespace
}  // namespace marlo::learning
