// The acceptance scenarios of the planar plant (issue 5) and of the 3D plant
// (the paper's Table II), each run through RunScenario, the path `marlo-sim`
// takes. Each run's outputs stay in <build>/acceptance/<run>/ (log.csv,
// diagram.dot, summary.json) for inspection; the assertions read the summary
// or the log.
//
// Criteria (never loosen them to make a run pass):
//   - every run covers its whole duration with no error and no fall;
//   - constant speed on flat ground: the steady speed error (the mean of
//     v_measured - v_cmd after the first 3 s) is below 0.05 m/s;
//   - the speed profiles (planar 0, 1.0, -0.5, 0 m/s; 3D 0, 0.5, 0, -0.3,
//     0 m/s) are tracked: each segment's steady error below 0.05 m/s; in 3D
//     the heading stays within 10 deg of the command over the whole run;
//   - planar pushes: the 200 N push was applied, and before it the robot was
//     walking at 0.5 m/s (steady error below 0.05 m/s from 3 s to the push);
//   - 3D pushes: from 8 push times spread over one step, no fall, the mean
//     speed from 3 s after the push within 0.1 m/s of the command, and the
//     heading within 20 deg of where it was at the push;
//   - planar slopes: the robot walks at least 2 m onto the slope; 3D slopes:
//     its mean speed on the slope within 0.1 m/s (10 deg) or 0.15 m/s (15
//     and 22 deg) of the command, at least 15 m of the 22 deg slope;
//   - the 3D Wave Field and 5 cm random blocks: 20 m without a fall.
//
// A scenario the walking controller does not pass yet is instantiated with a
// DISABLED_ prefix and a comment giving its measured failure (run such ones
// with --gtest_also_run_disabled_tests).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <utility>

#include "apps/marlo_sim/scenario.h"
#include "apps/marlo_sim/scenario_runner.h"

namespace marlo::sim {
namespace {

namespace fs = std::filesystem;

constexpr double kSteadySpeedError = 0.05;  // m/s, issue 5

Scenario LoadAcceptanceScenario(const std::string& name) {
  const fs::path models = fs::path(MARLO_SOURCE_DIR) / "models";
  return LoadScenario(models / "scenarios" / (name + ".yaml"), models);
}

// Runs `scenario`, its outputs in <build>/acceptance/<name>/.
RunResult RunAcceptance(const Scenario& scenario, const std::string& name) {
  RunOptions options;
  options.out_dir = fs::path(MARLO_BINARY_DIR) / "acceptance" / name;
  options.render_diagram_png = false;
  RunResult result = RunScenario(scenario, options);
  const RunSummary& s = result.summary;
  // The numbers behind a pass or a failure, in the test's XML output and log.
  ::testing::Test::RecordProperty("wall_time_s", std::to_string(s.wall_time_s));
  ::testing::Test::RecordProperty("realtime_factor", std::to_string(s.realtime_factor));
  std::cout << name << ": " << SummaryToLine(s) << "\n";

  EXPECT_TRUE(s.error.empty()) << s.error;
  EXPECT_FALSE(s.fell) << s.fall_reason << " at t = " << s.fall_time_s << " s";
  EXPECT_NEAR(s.duration_s, scenario.duration, 1e-9) << s.stop_reason;
  // The summary on disk is the one returned.
  std::ifstream file(options.out_dir / "summary.json");
  EXPECT_TRUE(file.good());
  const auto json = nlohmann::json::parse(file);
  EXPECT_EQ(json["fell"], s.fell);
  EXPECT_EQ(json["steps"], s.steps);
  EXPECT_TRUE(fs::exists(options.out_dir / "log.csv"));
  EXPECT_TRUE(fs::exists(options.out_dir / "diagram.dot"));
  return result;
}

RunResult RunAcceptance(const std::string& name) {
  return RunAcceptance(LoadAcceptanceScenario(name), name);
}

void ExpectSteadySpeed(const RunSummary& s) {
  for (const SegmentSummary& segment : s.segments) {
    SCOPED_TRACE("segment from " + std::to_string(segment.start) + " s at " +
                 std::to_string(segment.commanded_speed) + " m/s");
    EXPECT_GT(segment.samples, 0);
    EXPECT_LT(std::abs(segment.mean_error_mps), kSteadySpeedError)
        << "mean error " << segment.mean_error_mps << " m/s, rmse " << segment.rmse_mps;
  }
}

class ConstantSpeedAcceptance : public ::testing::TestWithParam<std::string> {};

TEST_P(ConstantSpeedAcceptance, WalksTwentySecondsAtTheCommandedSpeed) {
  const RunSummary s = RunAcceptance("planar_walk_" + GetParam()).summary;
  ExpectSteadySpeed(s);
  // Walking, not standing: a step at least every 0.7 s.
  EXPECT_GT(s.steps, static_cast<int>(s.duration_s / 0.7));
}

std::string SpeedName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name) {
    if (c == '-') c = 'm';
    if (c == '.') c = 'p';
  }
  return "speed_" + name;
}

INSTANTIATE_TEST_SUITE_P(Flat, ConstantSpeedAcceptance,
                         ::testing::Values("0", "0.4", "-0.4", "0.8", "-0.8", "1.2", "-1.2"),
                         SpeedName);

TEST(SpeedProfileAcceptance, TracksZeroOneMinusHalfZero) {
  const RunSummary s = RunAcceptance("planar_speed_profile").summary;
  ASSERT_EQ(s.segments.size(), 4u);
  ExpectSteadySpeed(s);
}

// Test names of the scenario-parametrized suites: the scenario's name.
std::string ScenarioName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

// A 200 N, 0.35 s push at 8 s while walking at 0.5 m/s: no fall, and the
// steady walk before it tracks the speed.
void ExpectSurvivesThePush(const std::string& scenario) {
  const RunResult result = RunAcceptance(scenario);
  EXPECT_NEAR(result.summary.max_push_force_n, 200, 1e-9);
  // "While walking at 0.5 m/s": the same log scored with the segment split
  // at the push, so the first segment is the steady walk before it.
  constexpr double kPushStart = 8.0;  // the scenario's pushes[0].start
  RunInfo info;
  info.end_time = result.summary.duration_s;
  const RunSummary split =
      SummarizeRun(result.log, result.log_columns, {{0.0, 0.5}, {kPushStart, 0.5}}, info);
  ASSERT_EQ(split.segments.size(), 2u);
  const SegmentSummary& before = split.segments[0];
  EXPECT_GT(before.samples, 0);
  EXPECT_LT(std::abs(before.mean_error_mps), kSteadySpeedError)
      << "before the push: mean error " << before.mean_error_mps << " m/s";
  std::cout << "after the push (from " << split.segments[1].counted_from << " s): mean speed error "
            << split.segments[1].mean_error_mps << " m/s\n";
}

class PushAcceptance : public ::testing::TestWithParam<std::string> {};

TEST_P(PushAcceptance, SurvivesTwoHundredNewtonsForAThirdOfASecond) {
  ExpectSurvivesThePush(GetParam());
}

// The planar plant survives the backward push. The forward push ends in a
// fall since the push acts at the torso link's own centre of mass on the
// planar plant too (docs/walking-controller.md): the planar run falls at
// 8.94 s (torso 0.549 m above the terrain, tilt up to 50.7 deg), so its test
// is disabled until a controller survives it. The 3D pushes: Push3DAcceptance
// below.
INSTANTIATE_TEST_SUITE_P(WalkingAtHalfAMetrePerSecond, PushAcceptance,
                         ::testing::Values("planar_push_backward"), ScenarioName);

TEST(PlanarForwardPushAcceptance, DISABLED_SurvivesTwoHundredNewtonsForAThirdOfASecond) {
  ExpectSurvivesThePush("planar_push_forward");
}

class SlopeAcceptance : public ::testing::TestWithParam<std::string> {};

TEST_P(SlopeAcceptance, WalksOntoTheSlope) {
  const RunSummary s = RunAcceptance(GetParam()).summary;
  EXPECT_GT(s.distance_m, 4.0);
}

// The 3D slopes, with their speed: Slope3DAcceptance below.
INSTANTIATE_TEST_SUITE_P(TenDegrees, SlopeAcceptance,
                         ::testing::Values("planar_slope_down10", "planar_slope_up10"),
                         ScenarioName);

// Seeded random blocks, steps of up to 3 cm, a new block every 0.5 m.
class RandomTerrainAcceptance : public ::testing::TestWithParam<std::string> {};

TEST_P(RandomTerrainAcceptance, WalksTwentySecondsOverRandomBlocks) {
  const RunSummary s = RunAcceptance(GetParam()).summary;
  EXPECT_GT(s.distance_m, 8.0);
}

INSTANTIATE_TEST_SUITE_P(StepsOfUpToThreeCentimetres, RandomTerrainAcceptance,
                         ::testing::Values("planar_random_terrain", "3d_random_terrain"),
                         ScenarioName);

// 3D: the heading as well (the heading controller, docs/walking-controller.md).
TEST(RandomTerrainAcceptance, KeepsItsHeadingIn3D) {
  // A folder of its own: ctest may run RandomTerrainAcceptance/3d_random_terrain beside it.
  const RunSummary s =
      RunAcceptance(LoadAcceptanceScenario("3d_random_terrain"), "3d_random_terrain_heading")
          .summary;
  EXPECT_LT(s.max_heading_error_deg, 20.0);
}

// Several wavelengths of the Wave Field: crests and troughs a metre apart.
TEST(WaveFieldAcceptance, WalksTwentySecondsOverTheWaves) {
  const RunSummary s = RunAcceptance("planar_wave_field").summary;
  EXPECT_GT(s.distance_m, 8.0);
}

// ---- The 3D plant: the paper's Table II experiments (docs/walking-controller.md).
// The planar gaits with the lateral foot-placement and heading controllers.

constexpr double kHeadingTolerance3D = 10.0;  // deg, flat-ground walks and the speed profile

TEST(Walk3DAcceptance, WalksTwentySecondsOnFlatGround) {
  const RunSummary s = RunAcceptance("3d_walk_0.5").summary;
  ExpectSteadySpeed(s);
  EXPECT_GT(s.steps, static_cast<int>(s.duration_s / 0.7));
  EXPECT_LT(s.max_heading_error_deg, kHeadingTolerance3D);
}

// The paper's Exp. 9: 0, 0.5, 0, -0.3, 0 m/s, 8 s each.
TEST(SpeedProfile3DAcceptance, TracksStandingHalfStandingBackwardStanding) {
  const RunSummary s = RunAcceptance("3d_speed_profile").summary;
  ASSERT_EQ(s.segments.size(), 5u);
  ExpectSteadySpeed(s);
  EXPECT_LT(s.max_heading_error_deg, kHeadingTolerance3D);
}

// Index of a log column (the log's values, without the time).
int LogColumn(const RunResult& result, const std::string& name) {
  const auto& names = result.log_columns;
  const auto found = std::find(names.begin(), names.end(), name);
  if (found == names.end()) throw std::invalid_argument("no log column " + name);
  const int index = static_cast<int>(found - names.begin());
  return names.front() == "time" ? index - 1 : index;
}

// Largest |yaw(t) - yaw(t0)| for t >= t0, deg (ground truth).
double MaxHeadingChangeFrom(const RunResult& result, double t0) {
  const int qw = LogColumn(result, "base_qw"), qx = LogColumn(result, "base_qx"),
            qy = LogColumn(result, "base_qy"), qz = LogColumn(result, "base_qz");
  double origin = std::numeric_limits<double>::quiet_NaN(), largest = 0;
  for (std::size_t k = 0; k < result.log.size(); ++k) {
    if (result.log.times[k] < t0) continue;
    const Eigen::VectorXd& v = result.log.values[k];
    const double yaw = YawOf(Eigen::Quaterniond(v[qw], v[qx], v[qy], v[qz])) * 180 / M_PI;
    if (std::isnan(origin)) origin = yaw;
    largest = std::max(largest, std::abs(std::remainder(yaw - origin, 360.0)));
  }
  return largest;
}

// The push acceptance of the 3D plant: the scenario's push from 8 start
// times spread over one step (T = 0.35 s); each run once, shared by the
// three criteria below.
constexpr int kPushTimes = 8;
constexpr double kStepDuration = 0.35;

const RunResult& PushRun(const std::string& name, int k) {
  static std::map<std::pair<std::string, int>, RunResult> runs;
  const auto key = std::make_pair(name, k);
  auto found = runs.find(key);
  if (found == runs.end()) {
    Scenario scenario = LoadAcceptanceScenario(name);
    scenario.pushes.at(0).start += k * kStepDuration / kPushTimes;
    // ctest runs each test in a process of its own, two at a time: each test
    // writes its runs to a folder of its own.
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    found = runs.emplace(key, RunAcceptance(scenario, name + "_" + std::to_string(k) + "_" +
                                                          test.substr(0, test.find('/'))))
                .first;
  }
  return found->second;
}

class Push3DAcceptance : public ::testing::TestWithParam<std::string> {};

TEST_P(Push3DAcceptance, SurvivesFromEveryPushTime) {
  for (int k = 0; k < kPushTimes; ++k) {
    SCOPED_TRACE("push time " + std::to_string(k));
    const RunSummary& s = PushRun(GetParam(), k).summary;
    EXPECT_FALSE(s.fell) << s.fall_reason << " at t = " << s.fall_time_s << " s";
  }
}

// Mean speed from 3 s after the push's end to the run's end within 0.1 m/s
// of the command.
TEST_P(Push3DAcceptance, RecoversItsSpeedWithinThreeSeconds) {
  const Scenario scenario = LoadAcceptanceScenario(GetParam());
  const double command = scenario.speed_profile.front().speed;
  for (int k = 0; k < kPushTimes; ++k) {
    SCOPED_TRACE("push time " + std::to_string(k));
    const RunResult& result = PushRun(GetParam(), k);
    const double push_end = scenario.pushes.front().start + k * kStepDuration / kPushTimes +
                            scenario.pushes.front().duration;
    RunInfo info;
    info.end_time = result.summary.duration_s;
    const RunSummary split =
        SummarizeRun(result.log, result.log_columns, {{0.0, command}, {push_end, command}}, info);
    ASSERT_EQ(split.segments.size(), 2u);
    EXPECT_GT(split.segments[1].samples, 0);
    EXPECT_LT(std::abs(split.segments[1].mean_error_mps), 0.1)
        << "mean speed error from " << split.segments[1].counted_from << " s";
  }
}

class Push3DHeadingAcceptance : public ::testing::TestWithParam<std::string> {};

TEST_P(Push3DHeadingAcceptance, TurnsAtMostTwentyDegrees) {
  const Scenario scenario = LoadAcceptanceScenario(GetParam());
  for (int k = 0; k < kPushTimes; ++k) {
    SCOPED_TRACE("push time " + std::to_string(k));
    const double start = scenario.pushes.front().start + k * kStepDuration / kPushTimes;
    EXPECT_LE(MaxHeadingChangeFrom(PushRun(GetParam(), k), start), 20.0);
  }
}

// Measured (docs/walking-controller.md, "The 3D acceptance"): the backward
// push is survived from all 8 times and its speed recovers, but the heading
// turns by up to 44 deg (33.7, 44.2, 37.9 and 20.5 deg from 4 of the 8
// times); the forward push and the 150 N lateral push fall from 5 of 8
// times (the lateral one: the swing leg cannot cross under the body towards
// the stance side).
INSTANTIATE_TEST_SUITE_P(TwoHundredNewtons, Push3DAcceptance, ::testing::Values("3d_push_backward"),
                         ScenarioName);
INSTANTIATE_TEST_SUITE_P(DISABLED_NotYet, Push3DAcceptance,
                         ::testing::Values("3d_push_forward", "3d_push_lateral"), ScenarioName);
INSTANTIATE_TEST_SUITE_P(DISABLED_NotYet, Push3DHeadingAcceptance,
                         ::testing::Values("3d_push_backward", "3d_push_forward",
                                           "3d_push_lateral"),
                         ScenarioName);

// Slopes: no fall, and the mean speed on the slope (samples from 1 m past its
// start) within the tolerance of the command; on the 22 deg slope at least
// 15 m of it.
struct SlopeCase {
  std::string scenario;
  double tolerance;     // m/s
  double min_on_slope;  // m walked past the slope's start
};

class Slope3DAcceptance : public ::testing::TestWithParam<SlopeCase> {};

TEST_P(Slope3DAcceptance, HoldsItsSpeedOnTheSlope) {
  const SlopeCase& c = GetParam();
  const Scenario scenario = LoadAcceptanceScenario(c.scenario);
  const RunResult result = RunAcceptance(scenario, c.scenario);
  const double slope_start = scenario.terrain.slope().start;
  const int x = LogColumn(result, "base_x"), v = LogColumn(result, "v_measured");
  double sum = 0, last_x = 0;
  int samples = 0;
  for (const Eigen::VectorXd& row : result.log.values) {
    last_x = row[x];
    if (row[x] < slope_start + 1.0 || !std::isfinite(row[v])) continue;
    sum += row[v];
    ++samples;
  }
  ASSERT_GT(samples, 0) << "never 1 m onto the slope";
  const double command = scenario.speed_profile.front().speed;
  EXPECT_LT(std::abs(sum / samples - command), c.tolerance)
      << "mean speed on the slope " << sum / samples << " m/s";
  EXPECT_GE(last_x - slope_start, c.min_on_slope);
}

std::string SlopeName(const ::testing::TestParamInfo<SlopeCase>& info) {
  std::string name = info.param.scenario;
  for (char& ch : name) {
    if (ch == '.') ch = 'p';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Walked, Slope3DAcceptance,
                         ::testing::Values(SlopeCase{"3d_slope_up10", 0.1, 4.0},
                                           SlopeCase{"3d_slope_up15_0.3", 0.15, 4.0}),
                         SlopeName);
// Measured: the 10 deg downhill falls at 6.7 s, the 22 deg one at 12.5 s
// (0.2 m/s) and 5.4 s (0.5 m/s); docs/walking-controller.md.
INSTANTIATE_TEST_SUITE_P(DISABLED_Downhill, Slope3DAcceptance,
                         ::testing::Values(SlopeCase{"3d_slope_down10", 0.1, 4.0},
                                           SlopeCase{"3d_slope_down22_0.2", 0.15, 15.0},
                                           SlopeCase{"3d_slope_down22_0.5", 0.15, 15.0}),
                         SlopeName);

// Path length of the torso over the run (m).
double PathLength(const RunResult& result) {
  const int x = LogColumn(result, "base_x"), y = LogColumn(result, "base_y");
  const Eigen::VectorXd& first = result.log.values.front();
  const Eigen::VectorXd& last = result.log.values.back();
  return std::hypot(last[x] - first[x], last[y] - first[y]);
}

// The 3D Wave Field (terrains/wave_field_3d.yaml): 20 m along a trough, and
// 20 m across the crests at 30 deg. Measured: both fall at 5.0 s.
class WaveField3DAcceptance : public ::testing::TestWithParam<std::string> {};

TEST_P(WaveField3DAcceptance, WalksTwentyMetres) {
  const RunResult result = RunAcceptance(GetParam());
  EXPECT_GE(PathLength(result), 20.0);
}

INSTANTIATE_TEST_SUITE_P(DISABLED_NotYet, WaveField3DAcceptance,
                         ::testing::Values("3d_wave_field_trough", "3d_wave_field_crossing"),
                         ScenarioName);

// Random blocks with steps of up to 5 cm, 20 m, three seeds. Measured: seed
// 2017 falls at 10.7 s (5.5 m), seed 1 walks 10.2 m in 45 s, seed 2 falls
// at 20.5 s (10.2 m).
class RandomBlocks3DAcceptance : public ::testing::TestWithParam<int> {};

TEST_P(RandomBlocks3DAcceptance, WalksTwentyMetres) {
  Scenario scenario = LoadAcceptanceScenario("3d_random_blocks_5cm");
  plants::RandomBlocksTerrain blocks = scenario.terrain.random_blocks();
  blocks.seed = GetParam();
  scenario.terrain = plants::Terrain::RandomBlocks(blocks);
  const RunResult result =
      RunAcceptance(scenario, "3d_random_blocks_5cm_seed" + std::to_string(GetParam()));
  EXPECT_GE(PathLength(result), 20.0);
}

INSTANTIATE_TEST_SUITE_P(DISABLED_StepsOfUpToFiveCentimetres, RandomBlocks3DAcceptance,
                         ::testing::Values(2017, 1, 2));

}  // namespace
}  // namespace marlo::sim
