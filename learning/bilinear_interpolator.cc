#include "learning/bilinear_interpolator.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "learning/interpolation_knots.h"

namespace marlo::learning {

BilinearInterpolator::BilinearInterpolator(std::string feature0, std::string feature1,
                                           std::vector<std::string> output_names)
    : Regressor({std::move(feature0), std::move(feature1)}, std::move(output_names)) {}

void BilinearInterpolator::Fit(const Eigen::MatrixXd& features, const Eigen::MatrixXd& outputs) {
  CheckTrainingData(features, outputs);
  std::vector<double> f0(features.rows()), f1(features.rows());
  for (Eigen::Index r = 0; r < features.rows(); ++r) {
    f0[r] = features(r, 0);
    f1[r] = features(r, 1);
  }
  grid0_ = DistinctKnots(f0);
  grid1_ = DistinctKnots(f1);
  const Eigen::Index cells = static_cast<Eigen::Index>(grid0_.size() * grid1_.size());
  values_ = Eigen::MatrixXd::Zero(cells, num_outputs());
  Eigen::VectorXd counts = Eigen::VectorXd::Zero(cells);
  for (Eigen::Index r = 0; r < features.rows(); ++r) {
    const Eigen::Index cell = FindKnot(grid0_, f0[r]) * static_cast<Eigen::Index>(grid1_.size()) +
                              FindKnot(grid1_, f1[r]);
    values_.row(cell) += outputs.row(r);
    counts[cell] += 1;
  }
  for (std::size_t i = 0; i < grid0_.size(); ++i) {
    for (std::size_t j = 0; j < grid1_.size(); ++j) {
      const Eigen::Index cell = static_cast<Eigen::Index>(i * grid1_.size() + j);
      if (counts[cell] == 0) {
        throw std::invalid_argument("bilinear_interpolation: the grid has no sample at " +
                                    feature_names_[0] + " = " + std::to_string(grid0_[i]) + ", " +
                                    feature_names_[1] + " = " + std::to_string(grid1_[j]));
      }
      values_.row(cell) /= counts[cell];
    }
  }
  feature_min_ = Eigen::Vector2d(grid0_.front(), grid1_.front());
  feature_max_ = Eigen::Vector2d(grid0_.back(), grid1_.back());
}

void BilinearInterpolator::Predict(const Eigen::Ref<const Eigen::VectorXd>& feature,
                                   Eigen::Ref<Eigen::VectorXd> output) const {
  CheckPredictSizes(feature.size(), output.size());
  if (grid0_.empty()) throw std::logic_error("bilinear_interpolation: predict before fit");
  const Bracket b0 = FindBracket(grid0_, feature[0]);
  const Bracket b1 = FindBracket(grid1_, feature[1]);
  const Eigen::Index n1 = static_cast<Eigen::Index>(grid1_.size());
  const Eigen::Index i0 = b0.lower, i1 = grid0_.size() > 1 ? b0.lower + 1 : b0.lower;
  const Eigen::Index j0 = b1.lower, j1 = grid1_.size() > 1 ? b1.lower + 1 : b1.lower;
  output = (1 - b0.zeta) * (1 - b1.zeta) * values_.row(i0 * n1 + j0).transpose() +
           (1 - b0.zeta) * b1.zeta * values_.row(i0 * n1 + j1).transpose() +
           b0.zeta * (1 - b1.zeta) * values_.row(i1 * n1 + j0).transpose() +
           b0.zeta * b1.zeta * values_.row(i1 * n1 + j1).transpose();
}

nlohmann::json BilinearInterpolator::ModelToJson() const {
  return {{"grid0", grid0_}, {"grid1", grid1_}, {"values", RowsToJson(values_)}};
}

void BilinearInterpolator::ModelFromJson(const nlohmann::json& model, const std::string& source) {
  try {
    grid0_ = model.at("grid0").get<std::vector<double>>();
    grid1_ = model.at("grid1").get<std::vector<double>>();
    CheckKnots(grid0_, "grid0");
    CheckKnots(grid1_, "grid1");
    values_ = RowsFromJson(model.at("values"), grid0_.size() * grid1_.size());
  } catch (const std::exception& e) {
    throw std::invalid_argument(source + ": bilinear_interpolation model: " + e.what());
  }
}

}  // namespace marlo::learning
