#include "learning/policy_evaluation.h"

#include <cmath>
#include <stdexcept>

#include "gait/bezier.h"

namespace marlo::learning {
namespace {
constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
constexpr int kPhaseSamples = 101;
}  // namespace

PolicyEvaluation EvaluatePolicy(const Regressor& regressor,
                                const Eigen::MatrixXd& training_features, PolicyData test_data) {
  PolicyEvaluation e;
  e.data = std::move(test_data);
  const Eigen::Index n = e.data.features.rows();
  if (e.data.feature_names != regressor.feature_names()) {
    throw std::invalid_argument("the testing data's features are not the policy's");
  }
  e.predicted.resize(n, gait::kAlphaSize);
  for (Eigen::Index i = 0; i < n; ++i) {
    e.predicted.row(i) =
        regressor.Predict(Eigen::VectorXd(e.data.features.row(i).transpose())).transpose();
  }
  const std::vector<bool> coincide = CoincidingRows(e.data.features, training_features);
  e.held_out.resize(static_cast<std::size_t>(n));
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < n; ++i) {
    e.held_out[static_cast<std::size_t>(i)] = !coincide[static_cast<std::size_t>(i)];
    if (e.held_out[static_cast<std::size_t>(i)]) rows.push_back(i);
  }
  e.held_out_count = static_cast<int>(rows.size());
  if (rows.empty()) {
    throw std::invalid_argument("every testing record coincides with a training record");
  }
  e.metrics = EvaluateRegression(kDegPerRad * e.data.alpha(rows, Eigen::all),
                                 kDegPerRad * e.predicted(rows, Eigen::all));

  e.qd_rmse_deg.setZero(n, gait::kJointCount);
  for (Eigen::Index i = 0; i < n; ++i) {
    gait::BezierGait truth, policy;
    truth.alpha = e.data.alpha.row(i).transpose();
    policy.alpha = e.predicted.row(i).transpose();
    Eigen::Matrix<double, gait::kJointCount, 1> sum = Eigen::Matrix<double, 5, 1>::Zero();
    for (int k = 0; k < kPhaseSamples; ++k) {
      const double t = truth.step_duration * k / (kPhaseSamples - 1);
      sum += (truth.Position(t) - policy.Position(t)).cwiseAbs2();
    }
    e.qd_rmse_deg.row(i) = (kDegPerRad * (sum / kPhaseSamples).cwiseSqrt()).transpose();
    if (!e.held_out[static_cast<std::size_t>(i)]) continue;
    for (int j = 0; j < gait::kJointCount; ++j) {
      if (e.qd_rmse_deg(i, j) > e.max_qd_rmse_deg || e.max_qd_rmse_joint < 0) {
        e.max_qd_rmse_deg = e.qd_rmse_deg(i, j);
        e.max_qd_rmse_joint = j;
        e.max_qd_rmse_record = e.data.ids[static_cast<std::size_t>(i)];
      }
    }
  }
  return e;
}

}  // namespace marlo::learning
