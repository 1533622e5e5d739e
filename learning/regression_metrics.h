#pragma once
// How closely a policy's outputs match a testing set (the paper's Fig. 6):
// per output the coefficient of determination
//   R^2 = 1 - sum (y - y_hat)^2 / sum (y - mean y)^2
// and the root mean square error. An output that is constant over the testing
// set has no R^2 (NaN); min_r2 then skips it and `constant_outputs` counts it.

#include <Eigen/Core>

namespace marlo::learning {

struct RegressionMetrics {
  Eigen::VectorXd r2;    // per output
  Eigen::VectorXd rmse;  // per output, the outputs' unit
  double min_r2 = 0;
  int min_r2_output = -1;
  double max_rmse = 0;
  int max_rmse_output = -1;
  int constant_outputs = 0;
};

// Rows are samples; both matrices the same size with at least one row.
RegressionMetrics EvaluateRegression(const Eigen::MatrixXd& truth,
                                     const Eigen::MatrixXd& predicted);

}  // namespace marlo::learning
