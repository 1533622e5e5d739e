#pragma once
// Linear interpolation over one feature, the paper's equations (1)-(2):
//   pi(phi) = (1 - zeta) alpha_i + zeta alpha_{i+1},
//   zeta = (phi - phi_i) / (phi_{i+1} - phi_i),
// with phi_i <= phi <= phi_{i+1} neighbouring training features. Outside the
// training range the nearest end is used (the caller clamps and reports).
// Samples sharing a feature value are averaged.

#include "learning/regressor.h"

namespace marlo::learning {

class LinearInterpolator final : public Regressor {
 public:
  LinearInterpolator(std::string feature_name, std::vector<std::string> output_names);
  std::string kind() const override { return "linear_interpolation"; }
  void Fit(const Eigen::MatrixXd& features, const Eigen::MatrixXd& outputs) override;
  void Predict(const Eigen::Ref<const Eigen::VectorXd>& feature,
               Eigen::Ref<Eigen::VectorXd> output) const override;
  using Regressor::Predict;

 private:
  nlohmann::json ModelToJson() const override;
  void ModelFromJson(const nlohmann::json& model, const std::string& source) override;
  std::vector<double> knots_;
  Eigen::MatrixXd values_;  // one row per knot
};

}  // namespace marlo::learning
