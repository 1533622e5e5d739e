#pragma once
// The training problem of a tanh network (learning/mlp_regressor.h) as a
// Ceres Solver least-squares problem, minimized by Levenberg-Marquardt:
//   sum over samples s and outputs o of (net_o(x_s) - y_os)^2 + lambda |p|^2.
// One residual block per (sample, output) with an analytic Jacobian; its
// parameter blocks are the hidden layers' weights (shared by all) and the
// output layer's row o (W_o, b_o). No two outputs share an output row, so
// Ceres eliminates the rows first (dense Schur complement) and factors a
// system only as large as the hidden layers. The hidden activations and their
// Jacobians are computed once per evaluation point (an EvaluationCallback)
// for all outputs.
//
// Parameters p are in MlpRegressor's layout: per layer W (row-major, out x
// in), then b.

#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <vector>

namespace marlo::learning {

struct MlpLevenbergMarquardtOptions {
  int max_iterations = 500;  // accepted LM steps
  // Stop after this many accepted steps without a lower score.
  int max_validation_failures = 6;
};

struct MlpLevenbergMarquardtResult {
  Eigen::VectorXd parameters;  // those with the lowest score seen
  double score = 0;            // their score
  int iterations = 0;          // the accepted step that reached them (0: the start)
};

class MlpLeastSquares {
 public:
  // layer_sizes: inputs, hidden layers, outputs; inputs: features x samples;
  // targets: outputs x samples (both normalized). Keeps references to both.
  MlpLeastSquares(std::vector<int> layer_sizes, const Eigen::MatrixXd& inputs,
                  const Eigen::MatrixXd& targets, double weight_decay);
  ~MlpLeastSquares();
  MlpLeastSquares(const MlpLeastSquares&) = delete;
  MlpLeastSquares& operator=(const MlpLeastSquares&) = delete;

  // The residuals (sample-major, output-minor, then sqrt(lambda) p in the
  // solver's block order) and their Jacobian by p (columns in p's layout).
  void Evaluate(const Eigen::VectorXd& parameters, Eigen::VectorXd* residuals,
                Eigen::MatrixXd* jacobian);

  // Levenberg-Marquardt from `initial`; score(p) is the early-stopping score
  // (lower is better), checked at the start and after every accepted step.
  MlpLevenbergMarquardtResult Minimize(const Eigen::VectorXd& initial,
                                       const MlpLevenbergMarquardtOptions& options,
                                       const std::function<double(const Eigen::VectorXd&)>& score);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace marlo::learning
