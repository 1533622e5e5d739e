#pragma once
// Policy files: a trained regressor and how it was trained, as the
// GaitPolicy block loads them. JSON, versioned:
//   {"format": "marlo-gait-policy", "version": 1, "name", "method",
//    "training": {"spec", "libraries", "kinds", "terrain_height", "speed_range", "samples",
//                 "features": [[...], ...], "fit_seconds"},
//    "testing": {"libraries"},   (optional; paths relative to the policy file's folder)
//    "regressor": {...}}  (learning/regressor.h)
// "training.features" keeps the training inputs so that an evaluation can
// tell held-out testing records from those that coincide with training ones.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "learning/policy_spec.h"
#include "learning/regressor.h"

namespace marlo::learning {

inline constexpr int kPolicyFileVersion = 1;

struct PolicyFile {
  std::string name;
  std::string method;
  std::filesystem::path spec;
  std::vector<std::string> libraries;
  RecordFilter filter;
  // The spec's own testing set (`testing.libraries`), absolute paths: files
  // store them relative to their folder, so a policy folder can move.
  std::vector<std::filesystem::path> testing_libraries;
  Eigen::MatrixXd training_features;
  double fit_seconds = 0;
  std::shared_ptr<Regressor> regressor;
};

// Fits the spec's method on its training data.
PolicyFile TrainPolicy(const PolicySpec& spec);

// Writes atomically; reads refusing another format, version, kind or size
// with an error naming the file and the field.
void WritePolicyFile(const std::filesystem::path& path, const PolicyFile& policy);
PolicyFile ReadPolicyFile(const std::filesystem::path& path);

}  // namespace marlo::learning
