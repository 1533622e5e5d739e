#pragma once
// One interface for every policy regressor (interpolation, SVR, neural
// network): fit on (features, outputs), predict, save and load. Features and
// outputs are named so a policy file cannot be applied to the wrong inputs.

#include <Eigen/Core>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace marlo::learning {

// The largest magnitude a stored model number may have (weights, support
// vectors, coefficients, values; the shipped ones stay below 1e4): beyond it
// a product overflows to infinity and a prediction turns NaN.
inline constexpr double kMaxModelValue = 1e9;

class Regressor {
 public:
  virtual ~Regressor() = default;
  virtual std::string kind() const = 0;
  int num_features() const { return static_cast<int>(feature_names_.size()); }
  int num_outputs() const { return static_cast<int>(output_names_.size()); }
  const std::vector<std::string>& feature_names() const { return feature_names_; }
  const std::vector<std::string>& output_names() const { return output_names_; }

  // features: one sample per row (n x num_features); outputs: n x num_outputs.
  virtual void Fit(const Eigen::MatrixXd& features, const Eigen::MatrixXd& outputs) = 0;
  // `output` must have num_outputs() elements.
  virtual void Predict(const Eigen::Ref<const Eigen::VectorXd>& feature,
                       Eigen::Ref<Eigen::VectorXd> output) const = 0;
  Eigen::VectorXd Predict(const Eigen::VectorXd& feature) const;

  // The range of each feature seen in training (for clamping).
  const Eigen::VectorXd& feature_min() const { return feature_min_; }
  const Eigen::VectorXd& feature_max() const { return feature_max_; }

  // Serialization: {"kind", "features", "outputs", "feature_min", "feature_max", "model"}.
  nlohmann::json ToJson() const;
  // Throws std::invalid_argument naming `source` and the field on a wrong
  // kind, a size mismatch, a missing field, a feature_min above its
  // feature_max, or a number that is not finite or beyond kMaxModelValue.
  static std::unique_ptr<Regressor> FromJson(const nlohmann::json& json, const std::string& source);

 protected:
  Regressor(std::vector<std::string> feature_names, std::vector<std::string> output_names);
  void CheckTrainingData(const Eigen::MatrixXd& features, const Eigen::MatrixXd& outputs) const;
  void CheckPredictSizes(Eigen::Index feature_size, Eigen::Index output_size) const;
  virtual nlohmann::json ModelToJson() const = 0;
  // A matrix as a JSON array of rows, and back (checking num_outputs() columns).
  static nlohmann::json RowsToJson(const Eigen::MatrixXd& rows);
  Eigen::MatrixXd RowsFromJson(const nlohmann::json& rows, std::size_t expected_rows) const;
  // Throws std::invalid_argument naming `field` and the index of the first
  // value that is not finite or beyond kMaxModelValue.
  static void CheckModelValues(const Eigen::Ref<const Eigen::MatrixXd>& values,
                               const std::string& field);
  virtual void ModelFromJson(const nlohmann::json& model, const std::string& source) = 0;
  // Inside a catch block of ModelFromJson: rethrows the error being handled
  // as std::invalid_argument "<source>: <kind> model: <what>" (unless its
  // message already starts with the source).
  [[noreturn]] void RethrowAsModelError(const std::string& source) const;

  std::vector<std::string> feature_names_;
  std::vector<std::string> output_names_;
  Eigen::VectorXd feature_min_, feature_max_;
};

}  // namespace marlo::learning
