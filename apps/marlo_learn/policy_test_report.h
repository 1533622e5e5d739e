#pragma once
// `marlo-learn test`: a policy file against a testing library. Writes
// PREFIX_alpha.csv (per alpha element: R^2 and RMSE in degrees),
// PREFIX_qd.csv (per testing record: features, held-out flag and the q^d
// RMSE per joint), PREFIX_fit.csv (features, optimized and predicted alpha)
// and PREFIX.png (each alpha element against the first feature, like the
// paper's Fig. 6), and returns the summary JSON line.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "learning/policy_evaluation.h"
#include "learning/policy_file.h"

namespace marlo::apps {

struct PolicyTestOptions {
  std::filesystem::path policy;
  // Testing libraries (records pooled); empty: the policy's own testing set
  // (its spec's testing.libraries), or default_data if it names none.
  std::vector<std::filesystem::path> data;
  std::vector<std::filesystem::path> default_data;
  std::filesystem::path out_prefix;  // empty: no files
  // Override the policy's own training filter for the testing records.
  std::optional<learning::RecordFilter> filter;
};

struct PolicyTestResult {
  learning::PolicyFile policy;
  learning::PolicyEvaluation evaluation;
  std::vector<std::filesystem::path> data;  // the testing libraries with a selected record
  std::string summary_json;                 // one line
};

PolicyTestResult TestPolicy(const PolicyTestOptions& options);

}  // namespace marlo::apps
