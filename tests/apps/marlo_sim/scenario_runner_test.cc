#include "apps/marlo_sim/scenario_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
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

// A streamed run keeps no samples, and its log.csv and summary are those of
// a run that keeps them all.
TEST_F(ScenarioRunnerTest, AStreamedRunKeepsNoSamplesAndWritesTheSameLogAndSummary) {
  const Scenario scenario = LoadScenario(kModels / "scenarios" / "planar_walk_0.4.yaml", kModels);
  std::string logs[2];
  RunSummary summaries[2];
  for (bool keep : {true, false}) {
    RunOptions options;
    options.out_dir = out_ / (keep ? "kept" : "streamed");
    options.duration = 0.5;
    options.render_diagram_png = false;
    options.keep_log = keep;
    const RunResult result = RunScenario(scenario, options);
    EXPECT_TRUE(result.summary.error.empty()) << result.summary.error;
    EXPECT_EQ(result.log.size(), keep ? 501u : 1u);
    std::ifstream in(options.out_dir / "log.csv");
    logs[keep] = std::string(std::istreambuf_iterator<char>(in), {});
    summaries[keep] = result.summary;
    EXPECT_FALSE(fs::exists(options.out_dir / "log.csv.partial"));
  }
  EXPECT_EQ(CountLines(out_ / "streamed" / "log.csv"), 502);
  EXPECT_EQ(logs[0], logs[1]);
  EXPECT_EQ(summaries[0].log_samples, 501);
  EXPECT_EQ(summaries[0].log_samples, summaries[1].log_samples);
  EXPECT_EQ(summaries[0].distance_m, summaries[1].distance_m);
  EXPECT_EQ(summaries[0].steps, summaries[1].steps);
  EXPECT_EQ(summaries[0].max_motor_torque_nm, summaries[1].max_motor_torque_nm);
  EXPECT_EQ(summaries[0].min_torso_height_m, summaries[1].min_torso_height_m);
}

// A full disk: log.csv.partial is a link to /dev/full, where every write
// fails with ENOSPC. The log is lost, the summary is not, and says why.
TEST_F(ScenarioRunnerTest, ALogThatCannotBeWrittenStillLeavesTheSummary) {
  fs::create_directories(out_);
  fs::create_symlink("/dev/full", out_ / "log.csv.partial");
  const Scenario scenario = LoadScenario(kModels / "scenarios" / "planar_walk_0.4.yaml", kModels);
  RunOptions options;
  options.out_dir = out_;
  options.duration = 0.5;
  options.render_diagram_png = false;
  options.keep_log = false;
  const RunResult result = RunScenario(scenario, options);
  EXPECT_THAT(result.summary.error, HasSubstr("log.csv not written: cannot write '"));
  EXPECT_THAT(result.summary.error, HasSubstr("No space left on device"));
  EXPECT_FALSE(fs::exists(out_ / "log.csv"));
  const nlohmann::json summary = ReadSummary();
  EXPECT_THAT(summary["error"].get<std::string>(), HasSubstr("No space left on device"));
  EXPECT_EQ(summary["log_samples"], 501);  // the whole run, summarized as it went
  EXPECT_EQ(summary["fell"], false);
}

// A previous run's results are removed first: a run that fails to build
// leaves no log.csv of another run beside its summary.
TEST_F(ScenarioRunnerTest, APreviousRunsFilesAreRemovedFirst) {
  fs::create_directories(out_);
  std::ofstream(out_ / "log.csv") << "time\n0\n";
  std::ofstream(out_ / "summary.json") << "{}\n";
  Scenario scenario = LoadScenario(kModels / "scenarios" / "planar_walk_0.4.yaml", kModels);
  std::ofstream(out_ / "broken.jsonl") << "not a gait library\n";
  scenario.policy = out_ / "broken.jsonl";
  RunOptions options;
  options.out_dir = out_;
  // The error names the scenario key that led to the bad file.
  EXPECT_THAT(
      [&] { RunScenario(scenario, options); },
      ::testing::ThrowsMessage<std::runtime_error>(HasSubstr(
          "planar_walk_0.4.yaml: policy: gait library '" + (out_ / "broken.jsonl").string())));
  EXPECT_FALSE(fs::exists(out_ / "log.csv"));
  EXPECT_THAT(ReadSummary()["error"].get<std::string>(),
              HasSubstr("building the simulation: policy: gait library '" +
                        (out_ / "broken.jsonl").string()));
}

TEST_F(ScenarioRunnerTest, ADurationPastTheScenarioLimitIsRefused) {
  const Scenario scenario = LoadScenario(kModels / "scenarios" / "planar_walk_0.4.yaml", kModels);
  RunOptions options;
  options.duration = 1e9;
  EXPECT_THAT([&] { RunScenario(scenario, options); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "the duration must be in (0, 3600] s (the scenario limit), found 1e+09")));
}

// Progress is reported as the run goes (here at every step: interval 0).
TEST_F(ScenarioRunnerTest, ProgressIsReported) {
  const Scenario scenario = LoadScenario(kModels / "scenarios" / "planar_walk_0.4.yaml", kModels);
  RunOptions options;
  options.duration = 0.05;
  options.progress_interval_s = 0;
  double last = -1, total = 0;
  int reports = 0;
  options.progress = [&](double t, double duration) {
    EXPECT_GE(t, last);
    last = t;
    total = duration;
    ++reports;
  };
  RunScenario(scenario, options);
  EXPECT_GT(reports, 10);
  EXPECT_EQ(total, 0.05);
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
