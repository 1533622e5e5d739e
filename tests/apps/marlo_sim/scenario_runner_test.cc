#include "apps/marlo_sim/scenario_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

namespace marlo::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kModels = fs::path(MARLO_SOURCE_DIR) / "models";

class ScenarioRunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    out_ = fs::path(::testing::TempDir()) / (std::string("marlo_sim_runner_") + info->name());
    fs::remove_all(out_);
  }
  void TearDown() override { fs::remove_all(out_); }
  nlohmann::json ReadSummary() const {
    std::ifstream in(out_ / "summary.json");
    EXPECT_TRUE(in.good()) << (out_ / "summary.json");
    return nlohmann::json::parse(in);
  }
  static int CountLines(const fs::path& path) {
    std::ifstream in(path);
    int lines = 0;
    for (std::string line; std::getline(in, line);) ++lines;
    return lines;
  }
  fs::path out_;
};

TEST_F(ScenarioRunnerTest, ShortRunWritesLogDiagramAndSummary) {
  const Scenario scenario = LoadScenario(kModels / "scenarios" / "planar_walk_0.4.yaml", kModels);
  RunOptions options;
  options.out_dir = out_;
  options.duration = 0.05;
  options.render_diagram_png = false;
  const RunResult result = RunScenario(scenario, options);
  EXPECT_TRUE(result.summary.error.empty()) << result.summary.error;
  EXPECT_NEAR(result.summary.duration_s, 0.05, 1e-12);
  EXPECT_EQ(result.summary.scenario, "planar_walk_0.4");
  ASSERT_EQ(result.written.size(), 3u);
  EXPECT_EQ(result.written[0], out_ / "diagram.dot");
  // One row per millisecond, t = 0 ... 0.05 s, and the header.
  EXPECT_EQ(result.summary.log_samples, 51);
  EXPECT_EQ(CountLines(out_ / "log.csv"), 52);
  const nlohmann::json summary = ReadSummary();
  EXPECT_EQ(summary["scenario"], "planar_walk_0.4");
  EXPECT_EQ(summary["log_samples"], 51);
  EXPECT_FALSE(summary.contains("error"));
  EXPECT_GT(fs::file_size(out_ / "diagram.dot"), 0u);
}

TEST_F(ScenarioRunnerTest, BenchmarkTimesEveryTick) {
  const Scenario scenario = LoadScenario(kModels / "scenarios" / "planar_walk_0.yaml", kModels);
  RunOptions options;
  options.duration = 0.02;
  options.benchmark = true;
  const RunResult result = RunScenario(scenario, options);
  EXPECT_TRUE(result.written.empty());
  ASSERT_TRUE(result.summary.tick_p50_us.has_value());
  ASSERT_TRUE(result.summary.tick_p99_us.has_value());
  EXPECT_GT(*result.summary.tick_p50_us, 0);
  EXPECT_GE(*result.summary.tick_p99_us, *result.summary.tick_p50_us);
  EXPECT_NEAR(result.summary.duration_s, 0.02, 1e-12);
}

TEST_F(ScenarioRunnerTest, AnInterruptStillWritesLogAndSummary) {
  const Scenario scenario = LoadScenario(kModels / "scenarios" / "planar_walk_0.4.yaml", kModels);
  std::atomic<bool> interrupt{true};
  RunOptions options;
  options.out_dir = out_;
  options.render_diagram_png = false;
  options.interrupt = &interrupt;
  const RunResult result = RunScenario(scenario, options);
  EXPECT_THAT(result.summary.error, HasSubstr("interrupted at t = "));
  EXPECT_LT(result.summary.duration_s, 0.01);
  EXPECT_TRUE(fs::exists(out_ / "log.csv"));
  EXPECT_THAT(ReadSummary()["error"].get<std::string>(), HasSubstr("interrupted"));
}

TEST_F(ScenarioRunnerTest, ABadPolicyFailsTheBuildAndTheSummarySaysSo) {
  fs::create_directories(out_);
  const fs::path policy = out_ / "broken.jsonl";
  std::ofstream(policy) << "this is not a gait library\n";
  Scenario scenario = LoadScenario(kModels / "scenarios" / "planar_walk_0.4.yaml", kModels);
  scenario.policy = policy;
  RunOptions options;
  options.out_dir = out_;
  EXPECT_THROW(RunScenario(scenario, options), std::exception);
  EXPECT_THAT(ReadSummary()["error"].get<std::string>(), HasSubstr("building the simulation: "));
}

}  // namespace
}  // namespace marlo::sim

namespace marlo::sim {
namespace {

// The closed loop (estimator, policy, tracker, supervisor) on the two plant
// engines: the same model and integrator, so the same walk to rounding.
TEST(ScenarioRunnerEnginesTest, BothEnginesWalkTheSameScenario) {
  RunSummary summaries[2];
  for (const plants::PlantEngine engine :
       {plants::PlantEngine::kSimbody, plants::PlantEngine::kJointSpace}) {
    Scenario scenario = LoadScenario(kModels / "scenarios" / "planar_push_backward.yaml", kModels);
    scenario.plant_options.engine = engine;
    RunOptions options;
    options.out_dir =
        fs::path(::testing::TempDir()) / ("marlo_sim_engines_" + plants::ToString(engine));
    options.duration = 10;  // through the 200 N push at 8 s
    options.render_diagram_png = false;
    summaries[static_cast<int>(engine)] = RunScenario(scenario, options).summary;
    fs::remove_all(options.out_dir);
  }
  const RunSummary& simbody = summaries[static_cast<int>(plants::PlantEngine::kSimbody)];
  const RunSummary& joint = summaries[static_cast<int>(plants::PlantEngine::kJointSpace)];
  ASSERT_TRUE(simbody.error.empty() && joint.error.empty()) << simbody.error << joint.error;
  EXPECT_FALSE(simbody.fell);
  EXPECT_FALSE(joint.fell);
  EXPECT_GT(simbody.max_push_force_n, 199.0);
  EXPECT_EQ(simbody.steps, joint.steps);
  EXPECT_NEAR(simbody.distance_m, joint.distance_m, 1e-6);
  EXPECT_NEAR(simbody.speed_rmse_mps, joint.speed_rmse_mps, 1e-6);
  EXPECT_NEAR(simbody.max_tilt_deg, joint.max_tilt_deg, 1e-6);
}

}  // namespace
}  // namespace marlo::sim
