#pragma once
// Support vector regression with a radial basis function kernel, trained by
// LIBSVM (epsilon-SVR) as in the paper: one model per output. Features are
// standardized and so is each output, so one hyperparameter grid fits all;
// C, gamma and epsilon are chosen per output by k-fold cross-validation on
// the training data alone (folds from a fixed seed: reproducible, and the
// same for any number of `jobs`: outputs and grid points run in parallel).
//
// A trained model is the support vectors, their coefficients and the bias of
// each output; prediction evaluates
//   y_n = sum_i coef_i exp(-gamma |x_n - sv_i|^2) - rho
// (LIBSVM's decision function) and undoes the output standardization.

#include <cstdint>
#include <vector>

#include "learning/column_scaling.h"
#include "learning/fit_progress.h"
#include "learning/regressor.h"

namespace marlo::learning {

struct SvrOptions {
  // Searched grids (standardized units for gamma and epsilon).
  std::vector<double> c_values = {1, 10, 100, 1000};
  std::vector<double> gamma_values = {0.1, 0.3, 1, 3};
  std::vector<double> epsilon_values = {0.003, 0.03};
  int folds = 5;
  std::uint32_t seed = 1;
  double solver_tolerance = 1e-4;  // LIBSVM's eps (stopping criterion)
  // How the fit runs, not what it computes: threads (0: one per hardware
  // thread) and a progress report per LIBSVM training.
  int jobs = 0;
  FitProgressCallback progress = {};
};

class SvrRegressor final : public Regressor {
 public:
  SvrRegressor(std::vector<std::string> feature_names, std::vector<std::string> output_names,
               SvrOptions options = {});
  std::string kind() const override { return "svr_rbf"; }
  void Fit(const Eigen::MatrixXd& features, const Eigen::MatrixXd& outputs) override;
  void Predict(const Eigen::Ref<const Eigen::VectorXd>& feature,
               Eigen::Ref<Eigen::VectorXd> output) const override;
  using Regressor::Predict;

  // One output's model and the hyperparameters cross-validation chose.
  struct OutputModel {
    double c = 0, gamma = 0, epsilon = 0;
    double cv_mse = 0;             // standardized units
    Eigen::MatrixXd support;       // standardized features, one vector per row
    Eigen::VectorXd coefficients;  // one per support vector
    double rho = 0;
  };
  const std::vector<OutputModel>& models() const { return models_; }

 private:
  nlohmann::json ModelToJson() const override;
  void ModelFromJson(const nlohmann::json& model, const std::string& source) override;

  SvrOptions options_;
  ColumnScaling feature_scaling_, output_scaling_;
  std::vector<OutputModel> models_;
};

}  // namespace marlo::learning
