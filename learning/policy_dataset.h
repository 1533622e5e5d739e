#pragma once
// The supervised-learning data of a gait policy: from the records of one or
// more gait libraries, the chosen features (names of gait::kFeatureNames) and
// alpha, the 30 Bezier coefficients (gait/bezier.h), of every solved record
// that passes the filter.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gait/gait_record.h"

namespace marlo::learning {

struct RecordFilter {
  std::vector<gait::GaitKind> kinds = {gait::GaitKind::kPeriodic};
  // Only records at this terrain height (within 1e-9 m) when set.
  std::optional<double> terrain_height;
  // Only records whose commanded speed is in [min, max] (m/s) when set.
  std::optional<std::pair<double, double>> speed_range;
};

struct PolicyData {
  std::vector<std::string> feature_names;
  Eigen::MatrixXd features;  // one record per row
  Eigen::MatrixXd alpha;     // one record per row, 30 columns
  std::vector<std::string> ids;
  std::vector<std::size_t> library;  // per row: the index of its library in `libraries`
};

// Throws std::invalid_argument naming an unknown feature.
double FeatureValue(const gait::GaitFeatures& features, const std::string& name);

// Solved records of `libraries` that pass `filter`; throws
// std::invalid_argument naming the libraries when nothing passes.
PolicyData SelectPolicyData(const std::vector<std::filesystem::path>& libraries,
                            const std::vector<std::string>& feature_names,
                            const RecordFilter& filter);

// Rows of `data` whose features equal a row of `reference` (within 1e-9 in
// every feature): the testing records that coincide with training records.
std::vector<bool> CoincidingRows(const Eigen::MatrixXd& data, const Eigen::MatrixXd& reference);

}  // namespace marlo::learning
