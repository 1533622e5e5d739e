// marlo-sim as a shell runs it: bad options get a message naming the option,
// and a stop signal (SIGTERM from a batch system, SIGHUP from a closed
// terminal, SIGINT) during real-time pacing still writes log.csv and
// summary.json, whose error names the signal.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/apps/common/program_run.h"

namespace marlo::sim {
namespace {

namespace fs = std::filesystem;
using marlo::testing::ProgramResult;
using marlo::testing::RunningProgram;
using marlo::testing::RunProgram;
using ::testing::HasSubstr;

const fs::path kScenario = fs::path(MARLO_SOURCE_DIR) / "models/scenarios/planar_walk_0.4.yaml";

class MarloSimCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("marlo_sim_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  ProgramResult Run(std::vector<std::string> args) {
    args.insert(args.begin(), MARLO_SIM_PROGRAM);
    return RunProgram(args, dir_ / "io");
  }
  fs::path dir_;
};

TEST_F(MarloSimCliTest, RefusesADurationPastTheScenarioLimit) {
  const ProgramResult r =
      Run({"--scenario", kScenario, "--out", dir_ / "out", "--benchmark", "--duration", "1e9"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("--duration"));
  EXPECT_THAT(r.err, HasSubstr("(0, 3600] (the scenario limit), found 1e9"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(MarloSimCliTest, RefusesARealtimeRateThatIsNoPace) {
  for (const char* rate : {"nan", "1e-300", "inf", "2000"}) {
    const ProgramResult r =
        Run({"--scenario", kScenario, "--out", dir_ / "out", "--realtime", rate});
    EXPECT_NE(r.exit_code, 0) << rate;
    EXPECT_THAT(r.err, HasSubstr("--realtime")) << rate;
    EXPECT_THAT(r.err, HasSubstr("expected 0 (as fast as possible) or a rate in [0.001, 1000], "
                                 "found " +
                                 std::string(rate)));
  }
}

TEST_F(MarloSimCliTest, RefusesAnEmptyOutputFolder) {
  const ProgramResult r = Run({"--scenario", kScenario, "--out", ""});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("--out"));
  EXPECT_THAT(r.err, HasSubstr("expected a folder, found an empty string"));
}

TEST_F(MarloSimCliTest, RefusesADeviceAsTheScenario) {
  const ProgramResult r = Run({"--scenario", "/dev/zero", "--out", dir_ / "out"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("/dev/zero: larger than 1 MiB; a scenario is a short YAML file"));
}

// Starts a paced run (a thousandth of real time: it would take hours), waits
// for it to start simulating, then sends `signal`.
ProgramResult InterruptPacedRun(const fs::path& dir, int signal) {
  const fs::path out = dir / "out";
  fs::create_directories(out);
  // A previous run's files, which must not pass for this run's.
  std::ofstream(out / "summary.json") << "{\"scenario\": \"an older run\"}\n";
  std::ofstream(out / "log.csv") << "time\n0\n";
  RunningProgram program({MARLO_SIM_PROGRAM, "--scenario", kScenario.string(), "--out",
                          out.string(), "--realtime", "0.001"},
                         dir / "io");
  // diagram.dot is written just before the simulation starts.
  for (int i = 0; i < 600 && !fs::exists(out / "diagram.dot"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(fs::exists(out / "diagram.dot"));
  EXPECT_FALSE(fs::exists(out / "summary.json")) << "the older run's summary is still there";
  EXPECT_FALSE(fs::exists(out / "log.csv")) << "the older run's log is still there";
  program.Signal(signal);
  return program.Wait();
}

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST_F(MarloSimCliTest, StopSignalsDuringPacingWriteTheLogAndTheSummary) {
  for (const auto& [signal, name] : std::vector<std::pair<int, std::string>>{
           {SIGTERM, "SIGTERM"}, {SIGHUP, "SIGHUP"}, {SIGINT, "SIGINT"}}) {
    SCOPED_TRACE(name);
    const ProgramResult r = InterruptPacedRun(dir_ / name, signal);
    EXPECT_EQ(r.term_signal, 0);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    const fs::path out = dir_ / name / "out";
    ASSERT_TRUE(fs::exists(out / "summary.json")) << r.err;
    const nlohmann::json summary = ReadJson(out / "summary.json");
    EXPECT_EQ(summary["scenario"], "planar_walk_0.4");
    EXPECT_THAT(summary["error"].get<std::string>(), HasSubstr("interrupted by " + name));
    EXPECT_TRUE(fs::exists(out / "log.csv"));
    EXPECT_FALSE(fs::exists(out / "log.csv.partial"));
  }
}

}  // namespace
}  // namespace marlo::sim
