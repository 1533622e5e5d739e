// Cost of one policy evaluation (features -> 30 alpha) for each shipped
// policy in models/policies/: the per-step work of the GaitPolicy block.
//   build/bench/bench/learning/learning_bench --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "learning/policy_file.h"

namespace {

void BM_Predict(benchmark::State& state, const std::string& name) {
  const auto policy = marlo::learning::ReadPolicyFile(std::filesystem::path(MARLO_SOURCE_DIR) /
                                                      "models/policies" / (name + ".json"));
  const auto& r = *policy.regressor;
  Eigen::VectorXd feature = (r.feature_min() + r.feature_max()) / 2;
  Eigen::VectorXd alpha(r.num_outputs());
  double sweep = 0;
  for (auto _ : state) {
    // Move the query so that no two calls see the same input.
    sweep = sweep > 1 ? 0 : sweep + 0.0137;
    feature[0] = r.feature_min()[0] + sweep * (r.feature_max()[0] - r.feature_min()[0]);
    r.Predict(feature, alpha);
    benchmark::DoNotOptimize(alpha.data());
  }
}

const int registered = [] {
  for (const char* name :
       {"speed_li", "speed_li_dense", "speed_svr", "speed_nn", "terrain_bili", "terrain_bili_dense",
        "terrain_svr", "terrain_nn", "transition_nn", "transition_svr", "unified_nn"}) {
    benchmark::RegisterBenchmark(("Predict/" + std::string(name)).c_str(),
                                 [name](benchmark::State& s) { BM_Predict(s, name); });
  }
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
