#include "learning/column_scaling.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

namespace marlo::learning {
namespace {

// A spread below this (relative to the column's magnitude) counts as constant.
double SafeInverse(double spread, double magnitude) {
  return spread > 1e-12 * std::max(1.0, magnitude) ? 1.0 / spread : 1.0;
}

}  // namespace

ColumnScaling ColumnScaling::Standardize(const Eigen::MatrixXd& data) {
  ColumnScaling s;
  s.offset = data.colwise().mean().transpose();
  s.scale.resize(data.cols());
  for (Eigen::Index j = 0; j < data.cols(); ++j) {
    const double variance = (data.col(j).array() - s.offset[j]).square().mean();
    s.scale[j] = SafeInverse(std::sqrt(variance), std::abs(s.offset[j]));
  }
  return s;
}

ColumnScaling ColumnScaling::MinMax(const Eigen::MatrixXd& data) {
  ColumnScaling s;
  const Eigen::VectorXd lo = data.colwise().minCoeff().transpose();
  const Eigen::VectorXd hi = data.colwise().maxCoeff().transpose();
  s.offset = 0.5 * (lo + hi);
  s.scale.resize(data.cols());
  for (Eigen::Index j = 0; j < data.cols(); ++j) {
    s.scale[j] = SafeInverse(0.5 * (hi[j] - lo[j]), std::abs(s.offset[j]));
  }
  return s;
}

Eigen::MatrixXd ColumnScaling::Apply(const Eigen::MatrixXd& data) const {
  return (data.rowwise() - offset.transpose()).array().rowwise() * scale.transpose().array();
}

Eigen::MatrixXd ColumnScaling::Invert(const Eigen::MatrixXd& normalized) const {
  return (normalized.array().rowwise() / scale.transpose().array()).matrix().rowwise() +
         offset.transpose();
}

nlohmann::json ColumnScaling::ToJson() const {
  return {{"offset", std::vector<double>(offset.data(), offset.data() + offset.size())},
          {"scale", std::vector<double>(scale.data(), scale.data() + scale.size())}};
}

ColumnScaling ColumnScaling::FromJson(const nlohmann::json& json, Eigen::Index expected_size,
                                      const std::string& what) {
  ColumnScaling s;
  try {
    const auto offset = json.at("offset").get<std::vector<double>>();
    const auto scale = json.at("scale").get<std::vector<double>>();
    if (static_cast<Eigen::Index>(offset.size()) != expected_size ||
        static_cast<Eigen::Index>(scale.size()) != expected_size) {
      throw std::invalid_argument("has " + std::to_string(offset.size()) + " offsets and " +
                                  std::to_string(scale.size()) + " scales, expected " +
                                  std::to_string(expected_size));
    }
    for (double k : scale) {
      if (!std::isfinite(k) || k <= 0 || k > 1e12) {
        throw std::invalid_argument("a scale is not a positive number up to 1e12");
      }
    }
    for (double o : offset) {
      if (!std::isfinite(o) || std::abs(o) > 1e12) {
        throw std::invalid_argument("an offset is not a finite number within +-1e12");
      }
    }
    s.offset = Eigen::Map<const Eigen::VectorXd>(offset.data(), expected_size);
    s.scale = Eigen::Map<const Eigen::VectorXd>(scale.data(), expected_size);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(what + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(what + " " + e.what());
  }
  return s;
}

}  // namespace marlo::learning
