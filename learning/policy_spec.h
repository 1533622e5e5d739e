#pragma once
// A policy training spec (YAML), as `marlo-learn train` reads it:
//
//   name: speed_nn                       # recorded in the policy file
//   method: mlp_tanh                     # linear_interpolation | bilinear_interpolation
//                                        # | svr_rbf | mlp_tanh
//   features: [commanded_speed]          # names of gait::kFeatureNames
//   training:
//     libraries: [../gaits/train_periodic.jsonl]   # relative to the spec's folder
//     kinds: [periodic]                  # periodic | transition | perturbed
//     terrain_height: 0.0                # optional: only records at this height
//     speed_range: [0.0, 0.6]            # optional: only commanded speeds in it, m/s
//   testing:                             # optional: the policy's own testing set,
//     libraries: [../gaits/test_periodic_dense.jsonl]   # which `marlo-learn test`
//                                        # and `report` use when given no other
//   svr: {c: [1, 10], gamma: [0.1, 1], epsilon: [0.01], folds: 5, seed: 1}    # optional
//   mlp: {hidden: [10], max_iterations: 500, validation_fraction: 0.15,
//         max_validation_failures: 6, restarts: 4, seed: 1}                   # optional
//
// Every error names the file and the key (gait::SpecError).

#include <filesystem>
#include <string>
#include <vector>

#include "learning/mlp_regressor.h"
#include "learning/policy_dataset.h"
#include "learning/svr_regressor.h"

namespace marlo::learning {

struct PolicySpec {
  std::filesystem::path source;
  std::string name;
  std::string method;
  std::vector<std::string> features;
  std::vector<std::filesystem::path> libraries;  // resolved against the spec's folder
  RecordFilter filter;
  std::vector<std::filesystem::path> testing_libraries;  // resolved like `libraries`
  SvrOptions svr;
  MlpOptions mlp;
};

PolicySpec LoadPolicySpec(const std::filesystem::path& file);

}  // namespace marlo::learning
