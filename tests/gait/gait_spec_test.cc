#include "gait/gait_spec.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace marlo::gait {
namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseGaitSpec(yaml, "spec.yaml");
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kGrid = R"(
kind: periodic_grid
speed: {min: -0.2, max: 0.4, step: 0.2}
terrain_height: {min: 0.0, max: 0.05, step: 0.05}
)";

TEST(GaitSpecTest, PeriodicGridExpandsToItsTasks) {
  const GaitSpec spec = ParseGaitSpec(kGrid, "spec.yaml");
  const std::vector<GaitTask> tasks = ExpandTasks(spec);
  ASSERT_EQ(tasks.size(), 8u);
  EXPECT_EQ(tasks[0].id, "periodic/v-0.200/h+0.000");
  EXPECT_EQ(tasks[3].id, "periodic/v+0.000/h+0.050");
  EXPECT_EQ(tasks[7].speed_index, 3);
  EXPECT_EQ(tasks[7].height_index, 1);
  EXPECT_DOUBLE_EQ(tasks[7].speed, 0.4);
  for (std::size_t i = 0; i < tasks.size(); ++i) EXPECT_EQ(tasks[i].index, static_cast<int>(i));
  const auto j = nlohmann::json::parse(spec.ToJson());
  EXPECT_EQ(j["kind"], "periodic_grid");
  EXPECT_EQ(j["optimizer"]["rk4_steps"], 64);
}

TEST(GaitSpecTest, PaperGridsHave65And275Gaits) {
  const GaitSpec train = ParseGaitSpec(R"(
kind: periodic_grid
speed: {min: -1.2, max: 1.2, step: 0.2}
terrain_height: {min: -0.1, max: 0.1, step: 0.05}
)",
                                       "train.yaml");
  EXPECT_EQ(ExpandTasks(train).size(), 65u);
  const GaitSpec test = ParseGaitSpec(R"(
kind: periodic_grid
speed: {min: -1.2, max: 1.2, step: 0.1}
terrain_height: {min: -0.1, max: 0.1, step: 0.02}
)",
                                      "test.yaml");
  EXPECT_EQ(ExpandTasks(test).size(), 275u);
}

TEST(GaitSpecTest, ErrorsNameTheKey) {
  EXPECT_EQ(ErrorOf("kind: periodic_grid\nspeed: {min: 0, max: 1, step: 0.5}\n"
                    "terrain_height: {min: 0, max: 0, step: 0.1}\nspeeed: 3\n"),
            "spec.yaml: 'speeed': unknown key (expected one of: kind, optimizer, speed, "
            "terrain_height)");
  EXPECT_EQ(ErrorOf("kind: periodic_grid\nspeed: {min: 0, max: 1, step: fast}\n"
                    "terrain_height: {min: 0, max: 0, step: 0.1}\n"),
            "spec.yaml: 'speed.step': expected a number, found 'fast'");
  EXPECT_EQ(ErrorOf("kind: periodic_grid\nspeed: {min: 0, max: 9, step: 0.5}\n"
                    "terrain_height: {min: 0, max: 0, step: 0.1}\n"),
            "spec.yaml: 'speed.max': expected a value in [-3, 3], found 9");
  EXPECT_EQ(ErrorOf("kind: periodic_grid\nspeed: {min: 0, max: 1, step: 0.3}\n"
                    "terrain_height: {min: 0, max: 0, step: 0.1}\n"),
            "spec.yaml: 'speed.step': expected (max - min) / step to be a whole number");
  EXPECT_EQ(ErrorOf("kind: periodic_grid\nspeed: {min: 0, max: 1, step: 0.5}\n"),
            "spec.yaml: 'terrain_height': missing");
  EXPECT_EQ(ErrorOf("kind: running\n"),
            "spec.yaml: 'kind': expected 'periodic_grid' or 'transition', found 'running'");
  EXPECT_EQ(ErrorOf("kind: periodic_grid\nspeed: {min: 0, max: 1, step: 0.5}\n"
                    "terrain_height: {min: 0, max: 0, step: 0.1}\noptimizer: {rk4_steps: 50}\n"),
            "spec.yaml: 'optimizer.rk4_steps': expected a multiple of 4");
  EXPECT_EQ(
      ErrorOf("kind: transition\nperiodic_library: /nonexistent/lib.jsonl\npairs: [[0, 1]]\n"),
      "spec.yaml: 'periodic_library': file '/nonexistent/lib.jsonl' does not exist");
  EXPECT_NE(ErrorOf("kind: [1, 2]\n").find("'kind': expected a string"), std::string::npos);
  EXPECT_THROW(LoadGaitSpec("/nonexistent/spec.yaml"), SpecError);
}

TEST(GaitSpecTest, TorsoPitchWeightIsReadAndKeptInTheCanonicalSpec) {
  const std::string grid =
      "kind: periodic_grid\nspeed: {min: 0, max: 1, step: 0.5}\n"
      "terrain_height: {min: 0, max: 0, step: 0.1}\n";
  const GaitSpec plain = ParseGaitSpec(grid, "spec.yaml");
  EXPECT_EQ(plain.optimizer.torso_pitch_weight, 0);
  // Absent when unused, so libraries built without the term keep their spec.
  EXPECT_EQ(plain.ToJson().find("torso_pitch_weight"), std::string::npos);
  const GaitSpec weighted =
      ParseGaitSpec(grid + "optimizer: {torso_pitch_weight: 1000}\n", "spec.yaml");
  EXPECT_EQ(weighted.optimizer.torso_pitch_weight, 1000);
  EXPECT_NE(weighted.ToJson().find("\"torso_pitch_weight\":1000"), std::string::npos);
  EXPECT_EQ(ErrorOf(grid + "optimizer: {torso_pitch_weight: -1}\n"),
            "spec.yaml: 'optimizer.torso_pitch_weight': expected a value in [0, 1e+06], found -1");
}

TEST(GaitSpecTest, TransitionSpecExpandsPairsTimesStarts) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("marlo_gait_spec_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "lib.jsonl") << ""; }
  const GaitSpec spec = ParseGaitSpec(R"(
kind: transition
periodic_library: lib.jsonl
steps: 3
pairs: [[0.0, 0.4], [0.4, 0.0]]
perturbations:
  - {d_theta: -15}
  - {d_swing_leg_rate: -114}
)",
                                      dir / "t.yaml");
  EXPECT_EQ(spec.periodic_library, dir / "lib.jsonl");
  ASSERT_EQ(spec.perturbations.size(), 2u);
  EXPECT_NEAR(spec.perturbations[0].d_theta, -15 * M_PI / 180, 1e-15);
  const auto tasks = ExpandTasks(spec);
  ASSERT_EQ(tasks.size(), 6u);
  EXPECT_EQ(tasks[0].kind, GaitKind::kTransition);
  EXPECT_EQ(tasks[1].kind, GaitKind::kPerturbed);
  EXPECT_EQ(tasks[0].id, "transition/v+0.000>v+0.400/h+0.000/p00");
  EXPECT_EQ(tasks[5].id, "perturbed/v+0.400>v+0.000/h+0.000/p02");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace marlo::gait
