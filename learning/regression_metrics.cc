#include "learning/regression_metrics.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace marlo::learning {

RegressionMetrics EvaluateRegression(const Eigen::MatrixXd& truth,
                                     const Eigen::MatrixXd& predicted) {
  if (truth.rows() != predicted.rows() || truth.cols() != predicted.cols() || truth.rows() == 0) {
    throw std::invalid_argument(
        "EvaluateRegression: truth and prediction sizes differ or are empty");
  }
  RegressionMetrics m;
  const Eigen::Index n = truth.rows(), k = truth.cols();
  m.r2.resize(k);
  m.rmse.resize(k);
  m.min_r2 = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < k; ++j) {
    const double residual = (truth.col(j) - predicted.col(j)).squaredNorm();
    const double total = (truth.col(j).array() - truth.col(j).mean()).square().sum();
    m.rmse[j] = std::sqrt(residual / static_cast<double>(n));
    const double scale = std::max(1.0, truth.col(j).cwiseAbs().maxCoeff());
    if (total <= 1e-24 * scale * scale * static_cast<double>(n)) {
      m.r2[j] = std::numeric_limits<double>::quiet_NaN();
      ++m.constant_outputs;
    } else {
      m.r2[j] = 1.0 - residual / total;
      if (m.r2[j] < m.min_r2) {
        m.min_r2 = m.r2[j];
        m.min_r2_output = static_cast<int>(j);
      }
    }
    if (m.max_rmse_output < 0 || m.rmse[j] > m.max_rmse) {
      m.max_rmse = m.rmse[j];
      m.max_rmse_output = static_cast<int>(j);
    }
  }
  if (m.min_r2_output < 0) m.min_r2 = std::numeric_limits<double>::quiet_NaN();
  return m;
}

}  // namespace marlo::learning
