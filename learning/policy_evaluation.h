#pragma once
// A policy against a testing set, the paper's Section VII-A and Fig. 6: per
// alpha element R^2 and RMSE (degrees: every alpha is a joint angle), and the
// RMSE of the desired trajectory q^d(t) over a step, per joint and record,
// between the policy's alpha and the optimized one (degrees, 101 samples of
// the phase). Testing records whose features coincide with a training
// record (the coarse grid is a subset of the fine one) are not held out; the
// held-out figures count the others only.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "learning/policy_dataset.h"
#include "learning/regression_metrics.h"
#include "learning/regressor.h"

namespace marlo::learning {

struct PolicyEvaluation {
  PolicyData data;             // the testing records
  Eigen::MatrixXd predicted;   // alpha per record
  std::vector<bool> held_out;  // per record
  int held_out_count = 0;
  RegressionMetrics metrics;    // over held-out records, RMSE in degrees
  Eigen::MatrixXd qd_rmse_deg;  // records x 5 joints
  double max_qd_rmse_deg = 0;   // over held-out records and joints
  std::string max_qd_rmse_record;
  int max_qd_rmse_joint = -1;
};

// `training_features` as the policy file stores them (may be empty: then
// every testing record counts as held out). Throws std::invalid_argument
// when no record is held out.
PolicyEvaluation EvaluatePolicy(const Regressor& regressor,
                                const Eigen::MatrixXd& training_features, PolicyData test_data);

}  // namespace marlo::learning
