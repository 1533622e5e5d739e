#pragma once
// Bilinear interpolation over two features on a full rectangular grid (the
// paper's Section VI-C): linear in each feature between the four grid
// neighbours. Fit requires a sample at every grid point (the grid is the set
// of distinct values of each feature) and names the first missing one.

#include "learning/regressor.h"

namespace marlo::learning {

class BilinearInterpolator final : public Regressor {
 public:
  BilinearInterpolator(std::string feature0, std::string feature1,
                       std::vector<std::string> output_names);
  std::string kind() const override { return "bilinear_interpolation"; }
  void Fit(const Eigen::MatrixXd& features, const Eigen::MatrixXd& outputs) override;
  void Predict(const Eigen::Ref<const Eigen::VectorXd>& feature,
               Eigen::Ref<Eigen::VectorXd> output) const override;
  using Regressor::Predict;

 private:
  nlohmann::json ModelToJson() const override;
  void ModelFromJson(const nlohmann::json& model, const std::string& source) override;
  std::vector<double> grid0_, grid1_;
  Eigen::MatrixXd values_;  // row i0 * grid1_.size() + i1
};

}  // namespace marlo::learning
