#include "learning/linear_interpolator.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "learning/interpolation_knots.h"

namespace marlo::learning {

LinearInterpolator::LinearInterpolator(std::string feature_name,
                                       std::vector<std::string> output_names)
    : Regressor({std::move(feature_name)}, std::move(output_names)) {}

void LinearInterpolator::Fit(const Eigen::MatrixXd& features, const Eigen::MatrixXd& outputs) {
  CheckTrainingData(features, outputs);
  std::vector<double> values(features.data(), features.data() + features.rows());
  knots_ = DistinctKnots(values);
  values_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(knots_.size()), num_outputs());
  Eigen::VectorXd counts = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(knots_.size()));
  for (Eigen::Index r = 0; r < features.rows(); ++r) {
    const int k = FindKnot(knots_, features(r, 0));
    values_.row(k) += outputs.row(r);
    counts[k] += 1;
  }
  for (Eigen::Index k = 0; k < values_.rows(); ++k) values_.row(k) /= counts[k];
  feature_min_ = Eigen::VectorXd::Constant(1, knots_.front());
  feature_max_ = Eigen::VectorXd::Constant(1, knots_.back());
}

void LinearInterpolator::Predict(const Eigen::Ref<const Eigen::VectorXd>& feature,
                                 Eigen::Ref<Eigen::VectorXd> output) const {
  CheckPredictSizes(feature.size(), output.size());
  if (knots_.empty()) throw std::logic_error("linear_interpolation: predict before fit");
  const Bracket b = FindBracket(knots_, feature[0]);
  if (knots_.size() == 1) {
    output = values_.row(0).transpose();
    return;
  }
  output = (1 - b.zeta) * values_.row(b.lower).transpose() +
           b.zeta * values_.row(b.lower + 1).transpose();
}

nlohmann::json LinearInterpolator::ModelToJson() const {
  return {{"knots", knots_}, {"values", RowsToJson(values_)}};
}

void LinearInterpolator::ModelFromJson(const nlohmann::json& model, const std::string& source) {
  try {
    knots_ = model.at("knots").get<std::vector<double>>();
    CheckKnots(knots_, "knots");
    values_ = RowsFromJson(model.at("values"), knots_.size());
  } catch (const std::exception& e) {
    throw std::invalid_argument(source + ": linear_interpolation model: " + e.what());
  }
}

}  // namespace marlo::learning
