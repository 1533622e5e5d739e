#pragma once
// A multilayer perceptron: tanh hidden layers, a linear output layer, inputs
// and outputs mapped to [-1, 1] (MATLAB's mapminmax), trained by
// Levenberg-Marquardt on the sum of squared errors as MATLAB's trainlm does,
// through Ceres Solver with an analytic Jacobian (learning/mlp_least_squares.h).
// A seeded part of the training
// data is held out for early stopping: training stops after
// `max_validation_failures` steps without a better validation error and
// keeps the best weights seen. Several seeded restarts, the best validation
// error wins. An optional L2 weight decay, chosen from a grid by k-fold
// cross-validation on the training data. All randomness comes from `seed`:
// a fit is reproducible, and the same for any number of `jobs` (restarts and
// folds run in parallel, each on its own seeded start).

#include <cstdint>
#include <vector>

#include "learning/column_scaling.h"
#include "learning/fit_progress.h"
#include "learning/regressor.h"

namespace marlo::learning {

// Hidden layers a network may have (a policy spec or file asking for more is
// refused): the parameter count stays well inside an int.
inline constexpr int kMaxHiddenNeurons = 1000;  // per layer
inline constexpr int kMaxHiddenLayers = 10;

struct MlpOptions {
  std::vector<int> hidden = {10};  // neurons per hidden layer
  int max_iterations = 500;        // LM steps per restart
  double validation_fraction = 0.15;
  int max_validation_failures = 6;
  int restarts = 4;
  std::uint32_t seed = 1;
  // lambda of the L2 penalty lambda |p|^2 added to the sum of squared errors
  // (normalized units), as MATLAB's regularization; 0: none. With more than
  // one value, the one with the lowest mean squared error of a seeded
  // `folds`-fold cross-validation on the training data is used.
  std::vector<double> weight_decays = {0.0};
  int folds = 5;
  // How the fit runs, not what it computes: threads (0: one per hardware
  // thread) and a progress report per finished restart.
  int jobs = 0;
  FitProgressCallback progress = {};
};

class MlpRegressor final : public Regressor {
 public:
  MlpRegressor(std::vector<std::string> feature_names, std::vector<std::string> output_names,
               MlpOptions options = {});
  std::string kind() const override { return "mlp_tanh"; }
  void Fit(const Eigen::MatrixXd& features, const Eigen::MatrixXd& outputs) override;
  void Predict(const Eigen::Ref<const Eigen::VectorXd>& feature,
               Eigen::Ref<Eigen::VectorXd> output) const override;
  using Regressor::Predict;

  // Layer sizes from inputs to outputs, e.g. {2, 10, 30}.
  std::vector<int> layer_sizes() const;
  int num_parameters() const;
  // What the best restart reached (normalized units, mean over outputs).
  struct TrainingReport {
    double training_mse = 0, validation_mse = 0;
    int iterations = 0, restart = 0;
    double weight_decay = 0;  // the one used
    double cv_mse = 0;        // its cross-validation error (0: not cross-validated)
  };
  const TrainingReport& training_report() const { return report_; }

  // Network output (normalized units) for normalized inputs, one sample per
  // column; the Jacobian of those outputs by the parameters when `jacobian`
  // is not null (rows: sample-major, output-minor). Public for the trainer
  // and tests of the analytic Jacobian.
  Eigen::MatrixXd Forward(const Eigen::VectorXd& parameters, const Eigen::MatrixXd& inputs,
                          Eigen::MatrixXd* jacobian = nullptr) const;
  const Eigen::VectorXd& parameters() const { return parameters_; }

 private:
  void FitWith(const Eigen::MatrixXd& features, const Eigen::MatrixXd& outputs, double weight_decay,
               int jobs, FitProgressCounter& progress);
  // Mean squared error of each weight decay's cross-validation.
  std::vector<double> CrossValidationErrors(const Eigen::MatrixXd& features,
                                            const Eigen::MatrixXd& outputs,
                                            FitProgressCounter& progress) const;
  nlohmann::json ModelToJson() const override;
  void ModelFromJson(const nlohmann::json& model, const std::string& source) override;

  MlpOptions options_;
  ColumnScaling input_scaling_, output_scaling_;
  Eigen::VectorXd parameters_;  // per layer: W (row-major, out x in), then b
  TrainingReport report_;
};

}  // namespace marlo::learning
