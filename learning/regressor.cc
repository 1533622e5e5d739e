#include "learning/regressor.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "learning/bilinear_interpolator.h"
#include "learning/linear_interpolator.h"
#include "learning/mlp_regressor.h"
#include "learning/svr_regressor.h"

namespace marlo::learning {
namespace {

std::vector<double> ToStd(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

Eigen::VectorXd FromStd(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

template <class T>
T Field(const nlohmann::json& json, const std::string& key, const std::string& source) {
  if (!json.contains(key)) {
    throw std::invalid_argument(source + ": regressor field '" + key + "' is missing");
  }
  try {
    return json.at(key).get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(source + ": regressor field '" + key +
                                "' has the wrong type: " + e.what());
  }
}

}  // namespace

Regressor::Regressor(std::vector<std::string> feature_names, std::vector<std::string> output_names)
    : feature_names_(std::move(feature_names)), output_names_(std::move(output_names)) {
  if (feature_names_.empty() || output_names_.empty()) {
    throw std::invalid_argument("Regressor: needs at least one feature and one output");
  }
}

Eigen::VectorXd Regressor::Predict(const Eigen::VectorXd& feature) const {
  Eigen::VectorXd output(num_outputs());
  Predict(feature, output);
  return output;
}

void Regressor::CheckTrainingData(const Eigen::MatrixXd& features,
                                  const Eigen::MatrixXd& outputs) const {
  if (features.cols() != num_features() || outputs.cols() != num_outputs() ||
      features.rows() != outputs.rows() || features.rows() == 0) {
    throw std::invalid_argument(kind() + ": training data is " + std::to_string(features.rows()) +
                                "x" + std::to_string(features.cols()) + " features and " +
                                std::to_string(outputs.rows()) + "x" +
                                std::to_string(outputs.cols()) + " outputs; expected n x " +
                                std::to_string(num_features()) + " and n x " +
                                std::to_string(num_outputs()) + " with n > 0");
  }
  if (!features.allFinite() || !outputs.allFinite()) {
    throw std::invalid_argument(kind() + ": training data contains NaN or infinity");
  }
}

void Regressor::CheckPredictSizes(Eigen::Index feature_size, Eigen::Index output_size) const {
  if (feature_size != num_features() || output_size != num_outputs()) {
    throw std::invalid_argument(kind() + ": predict called with " + std::to_string(feature_size) +
                                " features and room for " + std::to_string(output_size) +
                                " outputs; the model has " + std::to_string(num_features()) +
                                " and " + std::to_string(num_outputs()));
  }
}

nlohmann::json Regressor::RowsToJson(const Eigen::MatrixXd& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index k = 0; k < rows.rows(); ++k) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < rows.cols(); ++j) row.push_back(rows(k, j));
    out.push_back(row);
  }
  return out;
}

Eigen::MatrixXd Regressor::RowsFromJson(const nlohmann::json& json,
                                        std::size_t expected_rows) const {
  const auto rows = json.get<std::vector<std::vector<double>>>();
  if (rows.size() != expected_rows || rows.empty()) {
    throw std::invalid_argument("values has " + std::to_string(rows.size()) + " rows, expected " +
                                std::to_string(expected_rows));
  }
  Eigen::MatrixXd values(static_cast<Eigen::Index>(rows.size()), num_outputs());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (static_cast<int>(rows[k].size()) != num_outputs()) {
      throw std::invalid_argument("row " + std::to_string(k) + " has " +
                                  std::to_string(rows[k].size()) + " values for " +
                                  std::to_string(num_outputs()) + " outputs");
    }
    for (int j = 0; j < num_outputs(); ++j) values(static_cast<Eigen::Index>(k), j) = rows[k][j];
  }
  CheckModelValues(values, "values");
  return values;
}

void Regressor::CheckModelValues(const Eigen::Ref<const Eigen::MatrixXd>& values,
                                 const std::string& field) {
  for (Eigen::Index i = 0; i < values.rows(); ++i) {
    for (Eigen::Index j = 0; j < values.cols(); ++j) {
      const double v = values(i, j);
      if (std::isfinite(v) && std::abs(v) <= kMaxModelValue) continue;
      std::ostringstream out;
      out << field << "[" << i << "]";
      if (values.cols() > 1) out << "[" << j << "]";
      out << ": expected a finite number within +-" << kMaxModelValue << ", found " << v;
      throw std::invalid_argument(out.str());
    }
  }
}

void Regressor::RethrowAsModelError(const std::string& source) const {
  const std::string where = source + ": " + kind() + " model: ";
  try {
    throw;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(where + e.what());
  } catch (const std::exception& e) {
    const std::string text = e.what();
    throw std::invalid_argument(text.rfind(source, 0) == 0 ? text : where + text);
  }
}

nlohmann::json Regressor::ToJson() const {
  return {{"kind", kind()},
          {"features", feature_names_},
          {"outputs", output_names_},
          {"feature_min", ToStd(feature_min_)},
          {"feature_max", ToStd(feature_max_)},
          {"model", ModelToJson()}};
}

std::unique_ptr<Regressor> Regressor::FromJson(const nlohmann::json& json,
                                               const std::string& source) {
  const auto kind = Field<std::string>(json, "kind", source);
  const auto features = Field<std::vector<std::string>>(json, "features", source);
  const auto outputs = Field<std::vector<std::string>>(json, "outputs", source);
  std::unique_ptr<Regressor> regressor;
  if (kind == "linear_interpolation") {
    if (features.size() != 1) {
      throw std::invalid_argument(source + ": linear_interpolation needs 1 feature, the file has " +
                                  std::to_string(features.size()));
    }
    regressor = std::make_unique<LinearInterpolator>(features[0], outputs);
  } else if (kind == "bilinear_interpolation") {
    if (features.size() != 2) {
      throw std::invalid_argument(source +
                                  ": bilinear_interpolation needs 2 features, the file has " +
                                  std::to_string(features.size()));
    }
    regressor = std::make_unique<BilinearInterpolator>(features[0], features[1], outputs);
  } else if (kind == "svr_rbf") {
    regressor = std::make_unique<SvrRegressor>(features, outputs);
  } else if (kind == "mlp_tanh") {
    regressor = std::make_unique<MlpRegressor>(features, outputs);
  } else {
    throw std::invalid_argument(source + ": unknown regressor kind '" + kind +
                                "' (known: linear_interpolation, bilinear_interpolation, "
                                "svr_rbf, mlp_tanh)");
  }
  regressor->feature_min_ = FromStd(Field<std::vector<double>>(json, "feature_min", source));
  regressor->feature_max_ = FromStd(Field<std::vector<double>>(json, "feature_max", source));
  if (regressor->feature_min_.size() != regressor->num_features() ||
      regressor->feature_max_.size() != regressor->num_features()) {
    throw std::invalid_argument(source + ": feature_min/feature_max sizes do not match the " +
                                std::to_string(regressor->num_features()) + " features");
  }
  for (int j = 0; j < regressor->num_features(); ++j) {
    const double lo = regressor->feature_min_[j], hi = regressor->feature_max_[j];
    std::ostringstream out;
    out << source << ": regressor field 'feature_min'/'feature_max' of feature '"
        << features[static_cast<std::size_t>(j)] << "': ";
    if (!(std::abs(lo) <= kMaxModelValue) || !(std::abs(hi) <= kMaxModelValue)) {
      out << "expected finite numbers within +-" << kMaxModelValue << ", found [" << lo << ", "
          << hi << "]";
      throw std::invalid_argument(out.str());
    }
    if (lo > hi) {
      // The policy clamps each feature to [min, max]: lo > hi has no meaning.
      out << "feature_min " << lo << " is above feature_max " << hi;
      throw std::invalid_argument(out.str());
    }
  }
  if (!json.contains("model"))
    throw std::invalid_argument(source + ": regressor field 'model' is missing");
  regressor->ModelFromJson(json.at("model"), source);
  return regressor;
}

}  // namespace marlo::learning
