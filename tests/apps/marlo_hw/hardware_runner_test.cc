#include "apps/marlo_hw/hardware_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "apps/marlo_robot_emulator/robot_emulator.h"
#include "apps/marlo_sim/scenario.h"

namespace marlo::hw {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

diagrams::WalkingSimulationConfig PlanarWalk() {
  return sim::ToWalkingSimulationConfig(
      sim::LoadScenario(MARLO_SOURCE_DIR "/models/scenarios/planar_walk_0.8.yaml"));
}

HardwareRunOptions OptionsFor(const std::string& robot, const fs::path& out) {
  const diagrams::WalkingSimulationConfig sim = PlanarWalk();
  HardwareRunOptions options;
  options.config.controller = sim.controller;
  options.config.speed_profile = sim.speed_profile;
  options.config.hardware.robot = robot;
  options.config.hardware.local = "127.0.0.1:0";
  options.config.hardware.clock = systems::HardwareClock::kLockStep;
  options.duration = 0.3;
  options.out_dir = out;
  return options;
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(MARLO_BINARY_DIR) / "test_out" / name;
  fs::remove_all(dir);
  return dir;
}

std::string FirstLine(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(HardwareRunnerTest, LockStepRunAgainstTheEmulatorWritesLogAndSummary) {
  emulator::RobotEmulatorOptions emulator_options;
  emulator_options.bind = "127.0.0.1:0";
  emulator::RobotEmulator robot(PlanarWalk(), emulator_options);
  std::atomic<bool> stop{false};
  std::thread serving([&] { robot.Serve(stop); });
  const fs::path out = FreshDir("marlo_hw_lockstep");
  HardwareRunOptions options = OptionsFor(robot.address().ToString(), out);
  options.benchmark = true;
  options.ping_count = 20;
  const HardwareRunResult result = RunHardware(options);
  stop = true;
  serving.join();

  const HardwareRunSummary& s = result.summary;
  EXPECT_EQ(s.error, "");
  EXPECT_EQ(s.clock, "lock-step");
  EXPECT_DOUBLE_EQ(s.duration_s, 0.3);
  EXPECT_EQ(s.supervisor_mode, "walk") << s.supervisor_reason;
  EXPECT_EQ(s.hardware.commands_sent, 300u);  // connect request + the updates at 1..299 ms
  EXPECT_EQ(s.hardware.packets_accepted, 300u);
  ASSERT_TRUE(s.round_trip_p50_us && s.round_trip_p99_us && s.tick_p50_us);
  EXPECT_GT(*s.round_trip_p50_us, 0.0);
  EXPECT_LE(*s.round_trip_p50_us, *s.round_trip_p99_us);
  ASSERT_TRUE(s.ping_p50_us && s.ping_p99_us);  // the connect requests were answered
  EXPECT_LE(*s.ping_p50_us, *s.ping_p99_us);
  EXPECT_EQ(result.log.size(), 301u);  // 0, 1 ms, ..., 300 ms

  ASSERT_EQ(result.written.size(), 3u);
  EXPECT_EQ(result.written[0], out / "diagram.dot");
  EXPECT_EQ(FirstLine(out / "log.csv").rfind("time,base_x,base_y,base_z", 0), 0u);
  std::ifstream summary_file(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  EXPECT_EQ(summary["clock"], "lock-step");
  EXPECT_EQ(summary["hardware"]["commands_sent"], 300);
  EXPECT_EQ(summary["hardware"]["last_mode"], "run");
  EXPECT_EQ(summary["error"], "");
  EXPECT_TRUE(summary.contains("round_trip_p99_us"));
}

// No robot: the run ends with the connect error, and the files are written.
TEST(HardwareRunnerTest, MissingRobotIsReportedInTheSummary) {
  systems::UdpSocket silent(systems::UdpAddress::Parse("127.0.0.1:0"));
  const fs::path out = FreshDir("marlo_hw_no_robot");
  HardwareRunOptions options = OptionsFor(silent.local_address().ToString(), out);
  options.config.hardware.connect_timeout = 0.2;
  const HardwareRunResult result = RunHardware(options);
  EXPECT_THAT(result.summary.error,
              HasSubstr("no valid sensor packet from " + silent.local_address().ToString()));
  EXPECT_TRUE(fs::exists(out / "log.csv"));
  std::ifstream summary_file(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  EXPECT_THAT(summary["error"].get<std::string>(),
              HasSubstr("within 0.2 s of the connect request"));
}

TEST(HardwareRunnerTest, InterruptStopsTheRunAndSaysSo) {
  emulator::RobotEmulatorOptions emulator_options;
  emulator_options.bind = "127.0.0.1:0";
  emulator::RobotEmulator robot(PlanarWalk(), emulator_options);
  std::atomic<bool> stop{false};
  std::thread serving([&] { robot.Serve(stop); });
  std::atomic<bool> interrupted{true};
  HardwareRunOptions options = OptionsFor(robot.address().ToString(), {});
  options.interrupt = &interrupted;
  const HardwareRunResult result = RunHardware(options);
  stop = true;
  serving.join();
  EXPECT_THAT(result.summary.error, StartsWith("interrupted at t = "));
  EXPECT_LT(result.summary.duration_s, 0.3);
  EXPECT_TRUE(result.written.empty());
}

TEST(HardwareRunnerTest, BadDurationIsRejected) {
  HardwareRunOptions options = OptionsFor("127.0.0.1:9", {});
  options.duration = -1;
  EXPECT_THAT([&] { RunHardware(options); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::StrEq(
                  "RunHardware: duration must be a finite number > 0 s, got -1.000000")));
}

}  // namespace
}  // namespace marlo::hw
