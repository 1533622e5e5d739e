#include "apps/marlo_sim/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace marlo::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const fs::path kModels = fs::path(MARLO_SOURCE_DIR) / "models";

Scenario Parse(const std::string& text) {
  return ParseScenario(text, "test.yaml", fs::path(MARLO_SOURCE_DIR) / "models" / "scenarios",
                       kModels);
}

// A folder of its own for files a test writes.
class ScenarioFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / (std::string("marlo_sim_scenario_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  fs::path dir_;
};

TEST(ScenarioTest, DefaultsForAnEmptyMapping) {
  const Scenario s = Parse("{}");
  EXPECT_TRUE(s.planar);
  EXPECT_TRUE(s.plant_options.planar);
  EXPECT_DOUBLE_EQ(s.duration, 20);
  EXPECT_EQ(s.terrain, plants::Terrain::Flat());
  ASSERT_EQ(s.speed_profile.size(), 1u);
  EXPECT_DOUBLE_EQ(s.speed_profile[0].speed, 0);
  EXPECT_TRUE(s.pushes.empty());
  EXPECT_EQ(s.policy, (kModels / "gaits" / "train_periodic.jsonl").lexically_normal());
  EXPECT_EQ(s.urdf, (kModels / "marlo" / "marlo.urdf").lexically_normal());
  EXPECT_DOUBLE_EQ(s.log_period, 1e-3);
  EXPECT_DOUBLE_EQ(s.initial_speed, 0);
  EXPECT_EQ(s.seed, 0u);
  EXPECT_TRUE(s.fallback_policy.empty());
  EXPECT_TRUE(s.plant_options.contact.spin_friction);
}

TEST(ScenarioTest, ReadsEveryKey) {
  const Scenario s = Parse(R"(
description: everything at once
plant: 3d
duration: 12.5
terrain: {type: slope, angle_deg: 10, start: 1}
speed_profile:
  - {start: 0, speed: 0}
  - {start: 5, speed: 1.0}
  - {start: 10, speed: -0.5, heading_deg: 45}
pushes:
  - {start: 6, duration: 0.35, force: 200, direction: backward}
  - {start: 7, duration: 0.1, force: [10, -20, 5]}
  - {start: 8, duration: 0.2, force: 50, direction: left}
policy: gaits/test_periodic.jsonl
fallback_policy: policies/speed_li.json
plant_options:
  period: 0.0005
  friction: 0.8
  stiffness: 3e6
  dissipation: 1.0
  transition_velocity: 0.02
  spin_friction: false
  integrator: runge_kutta_merson
  accuracy: 1e-4
  engine: simbody
log_period: 0.01
initial_speed: 0.3
seed: 42
)");
  EXPECT_EQ(s.description, "everything at once");
  EXPECT_FALSE(s.planar);
  EXPECT_FALSE(s.plant_options.planar);
  EXPECT_DOUBLE_EQ(s.duration, 12.5);
  EXPECT_EQ(s.terrain.kind(), plants::TerrainKind::kSlope);
  EXPECT_DOUBLE_EQ(s.terrain.slope().angle_deg, 10);
  ASSERT_EQ(s.speed_profile.size(), 3u);
  EXPECT_DOUBLE_EQ(s.speed_profile[1].start, 5);
  EXPECT_DOUBLE_EQ(s.speed_profile[2].speed, -0.5);
  EXPECT_DOUBLE_EQ(s.speed_profile[1].heading, 0);
  EXPECT_DOUBLE_EQ(s.speed_profile[2].heading, M_PI / 4);
  ASSERT_EQ(s.pushes.size(), 3u);
  EXPECT_EQ(s.pushes[0].force, Eigen::Vector3d(-200, 0, 0));
  EXPECT_DOUBLE_EQ(s.pushes[0].duration, 0.35);
  EXPECT_EQ(s.pushes[1].force, Eigen::Vector3d(10, -20, 5));
  EXPECT_EQ(s.pushes[2].force, Eigen::Vector3d(0, 50, 0));
  EXPECT_EQ(s.policy, (kModels / "gaits" / "test_periodic.jsonl").lexically_normal());
  EXPECT_EQ(s.fallback_policy, (kModels / "policies" / "speed_li.json").lexically_normal());
  EXPECT_DOUBLE_EQ(s.plant_options.period, 5e-4);
  EXPECT_DOUBLE_EQ(s.plant_options.contact.friction, 0.8);
  EXPECT_DOUBLE_EQ(s.plant_options.contact.stiffness, 3e6);
  EXPECT_DOUBLE_EQ(s.plant_options.contact.dissipation, 1.0);
  EXPECT_DOUBLE_EQ(s.plant_options.contact.transition_velocity, 0.02);
  EXPECT_FALSE(s.plant_options.contact.spin_friction);
  EXPECT_EQ(s.plant_options.integrator, plants::IntegratorKind::kRungeKuttaMerson);
  EXPECT_DOUBLE_EQ(s.plant_options.accuracy, 1e-4);
  EXPECT_EQ(s.plant_options.engine, plants::PlantEngine::kSimbody);
  EXPECT_DOUBLE_EQ(s.log_period, 0.01);
  EXPECT_DOUBLE_EQ(s.initial_speed, 0.3);
  EXPECT_EQ(s.seed, 42u);

  const diagrams::WalkingSimulationConfig config = ToWalkingSimulationConfig(s);
  EXPECT_FALSE(config.controller.planar);
  EXPECT_FALSE(config.plant.planar);
  EXPECT_EQ(config.controller.policy, s.policy);
  EXPECT_EQ(config.controller.fallback_policy, s.fallback_policy);
  EXPECT_EQ(config.controller.urdf, s.urdf);
  EXPECT_EQ(config.terrain, s.terrain);
  EXPECT_EQ(config.speed_profile.size(), 3u);
  EXPECT_EQ(config.pushes.size(), 3u);
  EXPECT_DOUBLE_EQ(config.log_period, 0.01);
  EXPECT_DOUBLE_EQ(config.plant.contact.friction, 0.8);
}

TEST(ScenarioTest, SingleSpeedAndForwardPush) {
  const Scenario s = Parse(
      "speed: 0.5\npushes:\n  - {start: 5, duration: 0.35, force: 200, direction: forward}\n");
  ASSERT_EQ(s.speed_profile.size(), 1u);
  EXPECT_DOUBLE_EQ(s.speed_profile[0].start, 0);
  EXPECT_DOUBLE_EQ(s.speed_profile[0].speed, 0.5);
  EXPECT_EQ(s.pushes[0].force, Eigen::Vector3d(200, 0, 0));
}

TEST(ScenarioTest, CommandedSpeedAt) {
  const std::vector<diagrams::SpeedSegment> profile = {{0, 0}, {5, 1.0}, {10, -0.5}};
  EXPECT_DOUBLE_EQ(CommandedSpeedAt(profile, 0), 0);
  EXPECT_DOUBLE_EQ(CommandedSpeedAt(profile, 4.999), 0);
  EXPECT_DOUBLE_EQ(CommandedSpeedAt(profile, 5), 1.0);
  EXPECT_DOUBLE_EQ(CommandedSpeedAt(profile, 30), -0.5);
}

void ExpectError(const std::string& text, const std::string& key_and_line,
                 const std::string& what) {
  EXPECT_THAT([&] { Parse(text); }, ThrowsMessage<ScenarioError>(AllOf(
                                        HasSubstr("test.yaml: " + key_and_line), HasSubstr(what))))
      << text;
}

TEST(ScenarioTest, ControllerGains) {
  const Scenario defaults = Parse("duration: 5\n");
  EXPECT_EQ(defaults.speed_regulation_gain, 1.0);
  EXPECT_EQ(defaults.foot_placement_gain, 0.6);
  EXPECT_EQ(defaults.step_foot_placement_gain, 0.0);
  EXPECT_EQ(defaults.foot_placement_max_offset, 0.3);
  const Scenario s = Parse(
      "controller: {speed_regulation_gain: 1.5, foot_placement_gain: 0.4, "
      "foot_placement_max_offset: 0.25, step_foot_placement_gain: 0.1}\n");
  EXPECT_EQ(s.foot_placement_max_offset, 0.25);
  EXPECT_EQ(s.speed_regulation_gain, 1.5);
  EXPECT_EQ(s.foot_placement_gain, 0.4);
  EXPECT_EQ(s.step_foot_placement_gain, 0.1);
  const auto config = ToWalkingSimulationConfig(s);
  EXPECT_EQ(config.controller.speed_regulation_gain, 1.5);
  EXPECT_EQ(config.controller.foot_placement_gain, 0.4);
  EXPECT_EQ(config.controller.step_foot_placement_gain, 0.1);
  EXPECT_EQ(config.controller.foot_placement_max_offset, 0.25);
  EXPECT_EQ(defaults.max_speedup, 0.25);
  EXPECT_EQ(defaults.max_slowdown, 0.5);
  EXPECT_EQ(defaults.swing_extension_rate, 4.0);
  EXPECT_EQ(ToWalkingSimulationConfig(Parse("controller: {swing_extension_rate: 0}\n"))
                .controller.swing_extension_rate,
            0.0);
  EXPECT_EQ(defaults.swing_retraction_rate, 2.0);
  EXPECT_EQ(ToWalkingSimulationConfig(Parse("controller: {swing_retraction_rate: 1.5}\n"))
                .controller.swing_retraction_rate,
            1.5);
  ExpectError("controller: {swing_retraction_rate: -1}\n", "controller.swing_retraction_rate", "");
  // The 3D lateral foot placement's gains: the scenario's defaults are the
  // block's.
  const systems::LateralFootPlacementConfig lateral;
  EXPECT_EQ(defaults.lateral_velocity_gain, lateral.k_velocity);
  EXPECT_EQ(defaults.lateral_max_offset, lateral.max_offset);
  EXPECT_EQ(defaults.roll_kp, lateral.kp_roll);
  EXPECT_EQ(defaults.roll_kd, lateral.kd_roll);
  const auto tuned = ToWalkingSimulationConfig(
      Parse("controller: {lateral_velocity_gain: 0.35, lateral_max_offset: 0.2, roll_kp: 800, "
            "roll_kd: 80}\n"));
  EXPECT_EQ(tuned.controller.lateral.k_velocity, 0.35);
  EXPECT_EQ(tuned.controller.lateral.max_offset, 0.2);
  EXPECT_EQ(tuned.controller.lateral.kp_roll, 800);
  EXPECT_EQ(tuned.controller.lateral.kd_roll, 80);
  ExpectError("controller: {roll_kd: -1}\n", "controller.roll_kd", "");
  ExpectError("controller: {lateral_max_offset: 0.9}\n", "controller.lateral_max_offset", "");
  EXPECT_EQ(defaults.swing_retraction_max, 0.2);
  EXPECT_EQ(ToWalkingSimulationConfig(Parse("controller: {swing_retraction_max: 0.35}\n"))
                .controller.swing_retraction_max,
            0.35);
  ExpectError("controller: {swing_retraction_max: 1.5}\n", "controller.swing_retraction_max", "");
  // The 3D heading feedback: the scenario's defaults are the controller's.
  const diagrams::WalkingControllerConfig controller;
  EXPECT_EQ(defaults.heading_gain, controller.heading_gain);
  EXPECT_EQ(defaults.heading_max_offset, controller.heading_max_offset);
  EXPECT_EQ(defaults.heading_speed_gate, controller.heading_speed_gate);
  const auto heading = ToWalkingSimulationConfig(
      Parse("controller: {heading_gain: 0, heading_max_offset: 0.2, heading_speed_gate: 1}\n"));
  EXPECT_EQ(heading.controller.heading_gain, 0);
  EXPECT_EQ(heading.controller.heading_max_offset, 0.2);
  EXPECT_EQ(heading.controller.heading_speed_gate, 1);
  ExpectError("controller: {heading_gain: -1}\n", "controller.heading_gain", "");
  ExpectError("controller: {heading_speed_gate: 0}\n", "controller.heading_speed_gate", "");
  ExpectError("speed_profile: [{start: 0, speed: 0.5, heading_deg: .nan}]\n",
              "speed_profile[0].heading_deg", "");
  const auto limits =
      ToWalkingSimulationConfig(Parse("controller: {max_speedup: 0.3, max_slowdown: 0.6}\n"));
  EXPECT_EQ(limits.controller.max_speedup, 0.3);
  EXPECT_EQ(limits.controller.max_slowdown, 0.6);
  ExpectError("controller: {max_speedup: 0}\n", "controller.max_speedup", "");
  ExpectError("controller: {max_slowdown: 9}\n", "controller.max_slowdown", "");
  ExpectError("controller: {speed_gain: 1}\n", "controller.speed_gain (line 1)", "unknown key");
  ExpectError("controller: {foot_placement_gain: 9}\n", "controller.foot_placement_gain", "");
}

TEST(ScenarioTest, InitialPerturbationInDegrees) {
  EXPECT_TRUE(Parse("duration: 5\n").initial_perturbation.is_zero());
  const Scenario s =
      Parse("initial_perturbation: {d_theta: 2, d_theta_rate: -20, d_swing_leg_rate: 114}\n");
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  EXPECT_DOUBLE_EQ(s.initial_perturbation.d_theta, 2 * kDeg);
  EXPECT_DOUBLE_EQ(s.initial_perturbation.d_theta_rate, -20 * kDeg);
  EXPECT_DOUBLE_EQ(s.initial_perturbation.d_stance_leg_rate, 0);
  EXPECT_DOUBLE_EQ(s.initial_perturbation.d_swing_leg_rate, 114 * kDeg);
  EXPECT_DOUBLE_EQ(ToWalkingSimulationConfig(s).initial_perturbation.d_swing_leg_rate, 114 * kDeg);
  ExpectError("initial_perturbation: {d_theta: 45}\n", "initial_perturbation.d_theta", "");
  // Started on one gait, commanded another: the estimator is told the first.
  EXPECT_TRUE(std::isnan(ToWalkingSimulationConfig(s).initial_gait_speed));
  EXPECT_TRUE(std::isnan(ToWalkingSimulationConfig(s).controller.initial_step_speed));
  const auto started = ToWalkingSimulationConfig(Parse("speed: 0.5\ninitial_gait_speed: 0.1\n"));
  EXPECT_EQ(started.initial_gait_speed, 0.1);
  EXPECT_EQ(started.controller.initial_step_speed, 0.1);
  ExpectError("initial_gait_speed: 3\n", "initial_gait_speed", "");
  ExpectError("initial_perturbation: {d_torso: 1}\n", "initial_perturbation.d_torso (line 1)",
              "unknown key");
}

TEST(ScenarioTest, UnknownKeysAreErrors) {
  ExpectError("duration: 5\nspeeed: 1\n", "speeed (line 2)", "unknown key; expected one of:");
  ExpectError("pushes:\n  - {start: 1, duration: 0.2, force: 1, direction: forward, when: 2}\n",
              "pushes[0].when (line 2)", "unknown key; expected one of: direction, duration");
  ExpectError("plant_options: {period: 0.001, frction: 0.5}\n", "plant_options.frction (line 1)",
              "unknown key");
  ExpectError("speed_profile:\n  - {start: 0, sped: 1}\n", "speed_profile[0].sped (line 2)",
              "unknown key");
  ExpectError("terrain: {type: flat, hieght: 1}\n", "terrain.hieght", "");
}

TEST(ScenarioTest, WrongTypesAreErrors) {
  ExpectError("duration: long\n", "duration (line 1)", "expected a number, found \"long\"");
  ExpectError("duration: [1, 2]\n", "duration (line 1)", "expected a number, found a list");
  ExpectError("plant: {kind: planar}\n", "plant (line 1)", "expected a string, found a mapping");
  ExpectError("speed_profile: 0.5\n", "speed_profile (line 1)",
              "expected a non-empty list of {start, speed}, found a scalar");
  ExpectError("speed_profile: []\n", "speed_profile (line 1)", "found a empty list");
  ExpectError("pushes:\n  - {start: 1, duration: 0.2, force: strong, direction: forward}\n",
              "pushes[0].force (line 2)", "expected a number, found \"strong\"");
  ExpectError("pushes:\n  - {start: 1, duration: 0.2, force: [1, 2]}\n", "pushes[0].force (line 2)",
              "found a list of 2");
  ExpectError("pushes:\n  - {start: 1, duration: 0.2, force: {x: 1}}\n", "pushes[0].force (line 2)",
              "expected a number or a list of 3 numbers, found a mapping");
  ExpectError("pushes: {start: 1}\n", "pushes (line 1)", "expected a list of pushes");
  ExpectError("plant_options: 3\n", "plant_options (line 1)", "expected a mapping, found a scalar");
  ExpectError("seed: 1.5\n", "seed (line 1)", "expected an integer >= 0, found \"1.5\"");
  ExpectError("- 1\n- 2\n", "", "expected a mapping of scenario keys, found a list");
}

TEST(ScenarioTest, MissingAndConflictingKeysAreErrors) {
  ExpectError("pushes:\n  - {start: 1, force: 10, direction: forward}\n", "pushes[0] (line 2)",
              "missing key 'duration'");
  ExpectError("pushes:\n  - {start: 1, duration: 0.3, force: 10}\n", "pushes[0] (line 2)",
              "needs 'direction: forward|backward|left|right'");
  ExpectError("pushes:\n  - {start: 1, duration: 0.3, force: [1, 0, 0], direction: forward}\n",
              "pushes[0].direction (line 2)", "remove 'direction'");
  ExpectError("speed: 1\nspeed_profile: [{start: 0, speed: 1}]\n", "speed (line 1)",
              "either 'speed' or 'speed_profile'");
  ExpectError("terrain: {type: flat}\nterrain_file: terrains/flat.yaml\n", "terrain_file (line 2)",
              "either 'terrain' or 'terrain_file'");
  ExpectError("speed_profile:\n  - {speed: 1}\n", "speed_profile[0] (line 2)",
              "missing key 'start'");
}

TEST(ScenarioTest, OutOfRangeValuesAreErrors) {
  ExpectError("duration: 0\n", "duration (line 1)", "expected a number in (0, 3600] s, found 0");
  ExpectError("duration: .nan\n", "duration (line 1)", "expected a finite number");
  ExpectError("plant: biped\n", "plant (line 1)", "expected planar or 3d, found \"biped\"");
  ExpectError("speed: 3\n", "speed (line 1)", "expected a number in [-2, 2] m/s, found 3");
  ExpectError("speed_profile:\n  - {start: 1, speed: 0}\n", "speed_profile[0].start (line 2)",
              "the profile must start at 0 s");
  ExpectError("speed_profile:\n  - {start: 0, speed: 0}\n  - {start: 0, speed: 1}\n",
              "speed_profile[1].start (line 3)", "after the previous segment's 0 s");
  ExpectError("duration: 10\nspeed_profile:\n  - {start: 0, speed: 0}\n  - {start: 12, speed: 1}\n",
              "speed_profile[1].start (line 4)", "before the scenario's duration (10 s), found 12");
  ExpectError("pushes:\n  - {start: 1, duration: 0.3, force: 10, direction: up}\n",
              "pushes[0].direction (line 2)",
              "expected forward, backward, left or right, found \"up\"");
  ExpectError(
      "pushes:\n  - {start: 1, duration: 0.3, force: 10, direction: forward}\n"
      "  - {start: 2, duration: -1, force: 10, direction: forward}\n",
      "pushes[1].duration (line 3)", "expected a number in (0, 10] s, found -1");
  ExpectError(
      "duration: 5\npushes:\n  - {start: 5, duration: 0.3, force: 10, direction: forward}\n",
      "pushes[0].start (line 3)", "expected a time in [0, 5) s");
  ExpectError("pushes:\n  - {start: 1, duration: 0.3, force: -10, direction: forward}\n",
              "pushes[0].force (line 2)", "expected a number in [0, 2000] N");
  ExpectError("pushes:\n  - {start: 1, duration: 0.3, force: [3000, 0, 0]}\n",
              "pushes[0].force (line 2)", "at most 2000 N, found 3000 N");
  ExpectError("pushes:\n  - {start: 1, duration: 0.3, force: 10, direction: left}\n",
              "pushes[0].force (line 2)", "the planar plant moves in the x-z plane only");
  ExpectError("plant_options: {period: 0.01}\n", "plant_options.period (line 1)",
              "expected a number in [0.0001, 0.002] s, found 0.01");
  ExpectError("plant_options: {friction: -0.1}\n", "plant_options.friction (line 1)",
              "expected a number in [0, 5], found -0.1");
  ExpectError("plant_options: {stiffness: 0}\n", "plant_options.stiffness (line 1)",
              "expected a number in (0, 1e+12] N/m^1.5");
  ExpectError("plant_options: {accuracy: 0.5}\n", "plant_options.accuracy (line 1)",
              "expected a number in (0, 0.1]");
  ExpectError("plant_options: {spin_friction: maybe}\n", "plant_options.spin_friction (line 1)",
              "expected true or false, found \"maybe\"");
  ExpectError("plant_options: {integrator: leapfrog}\n", "plant_options.integrator (line 1)",
              "expected semi_explicit_euler2, semi_explicit_euler, runge_kutta3");
  ExpectError("plant_options: {engine: ode}\n", "plant_options.engine (line 1)",
              "expected simbody or joint_space, found \"ode\"");
  ExpectError("plant_options: {integrator: runge_kutta3}\n", "plant_options.integrator (line 1)",
              "the joint_space engine (the default) integrates with semi_explicit_euler or "
              "runge_kutta4");
  ExpectError("plant_options: {engine: simbody, integrator: runge_kutta4}\n",
              "plant_options.integrator (line 1)", "runge_kutta4 is the joint_space engine's");
  ExpectError("log_period: 0\n", "log_period (line 1)", "expected a number in [0.0001, 1] s");
  ExpectError("initial_speed: -5\n", "initial_speed (line 1)", "[-2, 2] m/s, found -5");
  ExpectError("seed: -3\n", "seed (line 1)", "expected an integer >= 0, found -3");
  ExpectError("terrain: {type: slope, angle_deg: 40}\n", "terrain.angle_deg", "found 40");
}

TEST(ScenarioTest, YamlSyntaxErrorsNameTheLine) {
  EXPECT_THAT([&] { Parse("duration: 5\npushes: [\n"); },
              ThrowsMessage<ScenarioError>(HasSubstr(
                  "test.yaml (line 3): YAML syntax error: end of sequence flow not found")));
}

TEST_F(ScenarioFileTest, MissingFilesAreErrors) {
  EXPECT_THAT([&] { LoadScenario(dir_ / "absent.yaml", kModels); },
              ThrowsMessage<ScenarioError>(
                  AllOf(HasSubstr("absent.yaml"), HasSubstr("cannot open the scenario file"))));
  const fs::path file = Write("s.yaml", "duration: 5\npolicy: gaits/nothing_here.jsonl\n");
  EXPECT_THAT([&] { LoadScenario(file, kModels); },
              ThrowsMessage<ScenarioError>(
                  AllOf(HasSubstr(file.string() + ": policy (line 2): file not found: "
                                                  "\"gaits/nothing_here.jsonl\" (tried "),
                        HasSubstr((dir_ / "gaits/nothing_here.jsonl").string()),
                        HasSubstr((kModels / "gaits/nothing_here.jsonl").string()))));
  const fs::path fallback = Write("f.yaml", "fallback_policy: policies/none.json\n");
  EXPECT_THAT([&] { LoadScenario(fallback, kModels); },
              ThrowsMessage<ScenarioError>(
                  HasSubstr("fallback_policy (line 1): file not found: \"policies/none.json\"")));
  const fs::path terrain = Write("t.yaml", "terrain_file: no_such_terrain.yaml\n");
  EXPECT_THAT([&] { LoadScenario(terrain, kModels); },
              ThrowsMessage<ScenarioError>(HasSubstr("terrain_file (line 1): file not found")));
  const fs::path urdf = Write("u.yaml", "urdf: /nonexistent/robot.urdf\n");
  EXPECT_THAT([&] { LoadScenario(urdf, kModels); },
              ThrowsMessage<ScenarioError>(
                  HasSubstr("urdf (line 1): file not found: \"/nonexistent/robot.urdf\" (tried "
                            "/nonexistent/robot.urdf)")));
  // Without a policy key the default must exist in the models folder given.
  const fs::path defaults = Write("d.yaml", "duration: 5\n");
  EXPECT_THAT([&] { LoadScenario(defaults, dir_); },
              ThrowsMessage<ScenarioError>(HasSubstr(
                  "policy: not given, and the default " +
                  (dir_ / "gaits" / "train_periodic.jsonl").string() + " does not exist")));
}

TEST_F(ScenarioFileTest, RelativePathsResolveNextToTheFileFirst) {
  Write("my_terrain.yaml", "terrain: {type: flat, height: 0.25}\n");
  Write("my_policy.jsonl", "");
  const fs::path file =
      Write("walk.yaml", "terrain_file: my_terrain.yaml\npolicy: my_policy.jsonl\n");
  const Scenario s = LoadScenario(file, kModels);
  EXPECT_EQ(s.name, "walk");
  EXPECT_EQ(s.file, file);
  EXPECT_EQ(s.terrain, plants::Terrain::Flat(0.25));
  EXPECT_EQ(s.policy, (dir_ / "my_policy.jsonl").lexically_normal());
  // Not next to the file: the models folder.
  const fs::path shipped = Write("shipped.yaml", "terrain_file: terrains/slope_up10.yaml\n");
  EXPECT_EQ(LoadScenario(shipped, kModels).terrain.kind(), plants::TerrainKind::kSlope);
}

// Every shipped scenario reads, and is what its name says.
TEST(ShippedScenariosTest, AllLoad) {
  const fs::path folder = kModels / "scenarios";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario s = LoadScenario(entry.path(), kModels);
    EXPECT_EQ(s.planar, s.name.rfind("planar_", 0) == 0);
    EXPECT_GT(s.duration, 0);
    ++count;
  }
  EXPECT_GE(count, 13);
  const Scenario walk = LoadScenario(folder / "planar_walk_-0.8.yaml", kModels);
  ASSERT_EQ(walk.speed_profile.size(), 1u);
  EXPECT_DOUBLE_EQ(walk.speed_profile[0].speed, -0.8);
  EXPECT_DOUBLE_EQ(walk.duration, 20);
  const Scenario push = LoadScenario(folder / "planar_push_backward.yaml", kModels);
  ASSERT_EQ(push.pushes.size(), 1u);
  EXPECT_EQ(push.pushes[0].force, Eigen::Vector3d(-200, 0, 0));
  EXPECT_DOUBLE_EQ(push.pushes[0].duration, 0.35);
  const Scenario profile = LoadScenario(folder / "planar_speed_profile.yaml", kModels);
  ASSERT_EQ(profile.speed_profile.size(), 4u);
  EXPECT_DOUBLE_EQ(profile.speed_profile[1].speed, 1.0);
  EXPECT_DOUBLE_EQ(profile.speed_profile[2].speed, -0.5);
  EXPECT_DOUBLE_EQ(profile.duration, 20);
}

TEST(ScenarioTest, ADuplicatedKeyIsAnError) {
  ExpectError("duration: 5\nspeed: 0.5\nduration: 6\n", "duration (line 3)",
              "duplicated key (first given (line 1))");
  ExpectError("plant_options:\n  friction: 0.6\n  friction: 0.9\n",
              "plant_options.friction (line 3)", "duplicated key (first given (line 2))");
}

TEST(ScenarioTest, TerrainHeightsAndStartsOutsideAnyWalkAreErrors) {
  ExpectError("terrain: {type: flat, height: 1e300}\n", "terrain.height (line 1)",
              "expected a value in [-1000, 1000] m, found 1e+300");
  ExpectError("terrain: {type: slope, angle_deg: 5, start: 1e308}\n", "terrain.start (line 1)",
              "expected a value in [-100000, 100000] m, found 1e+308");
}

TEST_F(ScenarioFileTest, AnErrorInATerrainFileNamesTheScenarioKeyThatLedThere) {
  const fs::path terrain = Write("bad_terrain.yaml", "terrain: {type: slope, angle_deg: 40}\n");
  const fs::path scenario = Write("s.yaml", "duration: 5\nterrain_file: bad_terrain.yaml\n");
  EXPECT_THAT([&] { LoadScenario(scenario, kModels); },
              ThrowsMessage<ScenarioError>(HasSubstr(
                  scenario.string() + ": terrain_file (line 2): " + terrain.string() +
                  ": terrain.angle_deg (line 1): expected a value in [-25, 25] deg, found 40")));
}

TEST_F(ScenarioFileTest, AFileLargerThanAScenarioIsRefusedUnread) {
  EXPECT_THAT([&] { LoadScenario("/dev/zero", kModels); },
              ThrowsMessage<ScenarioError>(
                  HasSubstr("/dev/zero: larger than 1 MiB; a scenario is a short YAML file")));
}

// Past stiffness x period^2 = 100 the fixed-step integrators diverge
// (docs/simulation.md has the measurements): refused, naming key and limit.
TEST(ScenarioTest, AStiffnessTheFixedStepCannotStepIsAnError) {
  ExpectError("plant_options: {stiffness: 1e9}\n", "plant_options.stiffness (line 1)",
              "the fixed-step integrator semi_explicit_euler steps a contact stiffness of at most "
              "1e+08 N/m^1.5 at period 0.001 s (stiffness x period^2 <= 100; stiffer contact "
              "diverges), found stiffness 1e+09");
  ExpectError(
      "plant_options: {stiffness: 5e7, period: 0.002, integrator: runge_kutta4}\n",
      "plant_options.stiffness (line 1)",
      "runge_kutta4 steps a contact stiffness of at most 2.5e+07 N/m^1.5 at period 0.002 s");
  EXPECT_DOUBLE_EQ(Parse("plant_options: {stiffness: 1e8}\n").plant_options.contact.stiffness, 1e8);
  // Simbody's error-controlled integrators shrink their step: no such limit.
  EXPECT_DOUBLE_EQ(
      Parse("plant_options: {stiffness: 1e12, engine: simbody, integrator: semi_explicit_euler2}\n")
          .plant_options.contact.stiffness,
      1e12);
}

}  // namespace
}  // namespace marlo::sim
