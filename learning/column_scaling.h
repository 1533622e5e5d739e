#pragma once
// A per-column affine normalization, x_n = (x - offset) .* scale, fitted on
// training data and stored with the model: the SVR standardizes its features
// and outputs, the neural network maps them to [-1, 1] as MATLAB's mapminmax
// does. A column that is constant in the training data keeps scale 1, so it
// maps to zero rather than to a division by zero.

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace marlo::learning {

struct ColumnScaling {
  Eigen::VectorXd offset;
  Eigen::VectorXd scale;

  // Zero mean and unit standard deviation per column.
  static ColumnScaling Standardize(const Eigen::MatrixXd& data);
  // [min, max] -> [-1, 1] per column.
  static ColumnScaling MinMax(const Eigen::MatrixXd& data);

  Eigen::Index size() const { return offset.size(); }
  // Rows of `data` normalized / returned to the original units.
  Eigen::MatrixXd Apply(const Eigen::MatrixXd& data) const;
  Eigen::MatrixXd Invert(const Eigen::MatrixXd& normalized) const;

  nlohmann::json ToJson() const;
  // Throws std::invalid_argument naming `what` when sizes differ from
  // `expected_size` or a scale is not finite and positive.
  static ColumnScaling FromJson(const nlohmann::json& json, Eigen::Index expected_size,
                                const std::string& what);
};

}  // namespace marlo::learning
