#include "apps/marlo_hw/hardware_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "apps/marlo_hw/operator_console.h"
#include "apps/marlo_robot_emulator/robot_emulator.h"
#include "apps/marlo_sim/scenario.h"

namespace marlo::hw {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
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
  options.stop_damping_s = 0.01;
  return options;
}

// Runs a command; its exit status and what it printed (stdout and stderr).
std::pair<int, std::string> RunCommand(const std::string& command) {
  std::string output;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return {-1, ""};
  char buffer[4096];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) output += buffer;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

const std::string kMarloHw = MARLO_BINARY_DIR "/apps/marlo_hw/marlo-hw";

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
  EXPECT_TRUE(s.started);
  // The connect request, the updates at 1..299 ms, then the stop: 10 damping
  // commands and one estop, each answered.
  EXPECT_EQ(s.hardware.commands_sent, 311u);
  EXPECT_EQ(s.hardware.packets_accepted, 311u);
  EXPECT_EQ(s.stop.damping_commands, 10u);
  EXPECT_EQ(s.stop.estop_commands, 1u);
  EXPECT_TRUE(s.stop.estop_acknowledged);
  EXPECT_EQ(s.hardware.last_mode, systems::CommandMode::kEstop);
  ASSERT_FALSE(s.faults.empty());
  EXPECT_EQ(s.faults.back().kind, "stop");
  EXPECT_EQ(s.faults.back().detail, "end of the run");
  ASSERT_TRUE(s.round_trip_p50_us && s.round_trip_p99_us && s.tick_p50_us);
  EXPECT_GT(*s.round_trip_p50_us, 0.0);
  EXPECT_LE(*s.round_trip_p50_us, *s.round_trip_p99_us);
  ASSERT_TRUE(s.ping_p50_us && s.ping_p99_us);  // the connect requests were answered
  EXPECT_LE(*s.ping_p50_us, *s.ping_p99_us);
  EXPECT_EQ(result.log.size(), 301u);  // 0, 1 ms, ..., 300 ms
  EXPECT_EQ(result.hardware_log.size(), 301u);
  // The t = 0 row has the connect reply's encoders, not zeros.
  const std::vector<std::string> columns = diagrams::WalkingLogColumns();
  const auto q = std::find(columns.begin(), columns.end(), "q_right_motor_b") - columns.begin();
  EXPECT_NE(result.log.values[0][q], 0.0);
  EXPECT_EQ(result.log.values[0][q], result.log.values[1][q]);  // no step between them

  ASSERT_EQ(result.written.size(), 3u);
  EXPECT_EQ(result.written[0], out / "diagram.dot");
  EXPECT_EQ(FirstLine(out / "log.csv").rfind("time,base_x,base_y,base_z", 0), 0u);
  EXPECT_THAT(FirstLine(out / "log.csv"),
              ::testing::EndsWith(",hw_mode,hw_fault,hw_commands_sent,hw_packets_accepted"));
  std::ifstream summary_file(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  EXPECT_EQ(summary["clock"], "lock-step");
  EXPECT_EQ(summary["hardware"]["commands_sent"], 311);
  EXPECT_EQ(summary["hardware"]["last_mode"], "estop");
  EXPECT_EQ(summary["stop"]["estop_acknowledged"], true);
  ASSERT_TRUE(summary["faults"].is_array());
  EXPECT_EQ(summary["faults"].back()["kind"], "stop");
  EXPECT_EQ(summary["faults"].back()["commanded"], "damping");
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
  EXPECT_FALSE(result.summary.started);  // nothing ran: marlo-hw exits 1
  EXPECT_EQ(result.summary.stop.damping_commands, 0u);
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
  // The interrupt, too, ends in damping and an acknowledged estop.
  EXPECT_EQ(result.summary.stop.damping_commands, 10u);
  EXPECT_TRUE(result.summary.stop.estop_acknowledged);
  EXPECT_EQ(result.summary.hardware.last_mode, systems::CommandMode::kEstop);
}

// The operator console drives the run: its speed is the command, its
// e-stop sends estop; the status line is called as the run goes.
TEST(HardwareRunnerTest, OperatorConsoleCommandsTheRun) {
  emulator::RobotEmulatorOptions emulator_options;
  emulator_options.bind = "127.0.0.1:0";
  emulator::RobotEmulator robot(PlanarWalk(), emulator_options);
  std::atomic<bool> stop{false};
  std::thread serving([&] { robot.Serve(stop); });
  OperatorConsole console(0.8, nullptr);
  ASSERT_EQ(console.HandleMessage("MRLO-OP 1 speed 0.35"), "");
  HardwareRunOptions options = OptionsFor(robot.address().ToString(), {});
  options.config.operator_command = [&](double) { return console.Command(); };
  options.config.operator_request = [&] { return console.Request(); };
  int lines = 0;
  options.on_status = [&](const systems::HardwareStatus& hardware, const std::string& mode,
                          double v) {
    EXPECT_FALSE(OperatorStatusLine(console.state(), mode, v, hardware).empty());
    ++lines;
    if (lines == 2) console.HandleKey('e');  // at t = 0.2 s
  };
  const HardwareRunResult result = RunHardware(options);
  stop = true;
  serving.join();
  EXPECT_EQ(lines, 2);  // t = 0 and 0.2 s
  const std::vector<std::string> columns = diagrams::WalkingLogColumns();
  const auto v_cmd = std::find(columns.begin(), columns.end(), "v_cmd") - columns.begin();
  EXPECT_DOUBLE_EQ(result.log.values[100][v_cmd], 0.35);
  EXPECT_EQ(result.hardware_log.values[100][0], 0.0);    // run
  EXPECT_EQ(result.hardware_log.values.back()[0], 2.0);  // estop
  ASSERT_FALSE(result.summary.faults.empty());
  EXPECT_EQ(result.summary.faults.front().kind, "operator_estop");
  EXPECT_NEAR(result.summary.faults.front().start_s, 0.2, 0.0015);
}

// Real time: the loop's timing is measured (figures, not assertions on
// them: the machine is shared), and the run ends in damping and estop.
TEST(HardwareRunnerTest, RealTimeRunMeasuresThePeriodJitter) {
  emulator::RobotEmulatorOptions emulator_options;
  emulator_options.bind = "127.0.0.1:0";
  emulator_options.lockstep = false;
  emulator::RobotEmulator robot(PlanarWalk(), emulator_options);
  std::atomic<bool> stop{false};
  std::thread serving([&] { robot.Serve(stop); });
  HardwareRunOptions options = OptionsFor(robot.address().ToString(), {});
  options.config.hardware.clock = systems::HardwareClock::kRealTime;
  options.duration = 0.1;
  const HardwareRunResult result = RunHardware(options);
  stop = true;
  serving.join();
  const HardwareRunSummary& s = result.summary;
  EXPECT_TRUE(s.started);
  EXPECT_EQ(s.error, "");
  ASSERT_TRUE(s.period_jitter_p50_us && s.period_jitter_p99_us && s.period_jitter_p999_us &&
              s.period_jitter_max_us && s.missed_periods);
  EXPECT_LE(*s.period_jitter_p50_us, *s.period_jitter_p99_us);
  EXPECT_LE(*s.period_jitter_p99_us, *s.period_jitter_p999_us);
  EXPECT_LE(*s.period_jitter_p999_us, *s.period_jitter_max_us);
  EXPECT_GE(*s.missed_periods, 0);
  EXPECT_EQ(s.hardware.last_mode, systems::CommandMode::kEstop);
  EXPECT_NE(HardwareSummaryToJson(s).find("\"period_jitter_p999_us\""), std::string::npos);
}

// Stale sensors in real time: a proxy between the block and the emulator
// drops the robot's packets for 150 commands. With the block's watchdog at
// 100 ms, the controller's own stale check (20 ticks) trips first; from
// then on the commands are damping, never zero-torque run commands (limp).
TEST(HardwareRunnerTest, StaleSensorsDampNeverLimp) {
  emulator::RobotEmulatorOptions emulator_options;
  emulator_options.bind = "127.0.0.1:0";
  emulator_options.lockstep = false;
  emulator::RobotEmulator robot(PlanarWalk(), emulator_options);
  std::atomic<bool> stop{false};
  std::thread serving([&] { robot.Serve(stop); });
  systems::UdpSocket proxy(systems::UdpAddress::Parse("127.0.0.1:0"));
  std::mutex mutex;
  std::vector<systems::CommandPacket> commands;
  constexpr std::uint64_t kGapStart = 150, kGapEnd = 300;  // command sequences
  std::thread forwarding([&] {
    std::optional<systems::UdpAddress> block;
    std::uint64_t newest = 0;
    while (!stop) {
      auto d = proxy.Receive(std::chrono::milliseconds(10));
      if (!d) continue;
      if (d->from == robot.address()) {
        const bool muted = newest >= kGapStart && newest < kGapEnd;
        if (block && !muted) proxy.SendTo(d->bytes, *block);
      } else {
        block = d->from;
        const auto command = systems::DecodeCommandPacket(d->bytes);
        if (command.ok()) {
          std::lock_guard lock(mutex);
          commands.push_back(command.packet);
          newest = std::max(newest, command.packet.sequence);
        }
        proxy.SendTo(d->bytes, robot.address());
      }
    }
  });
  HardwareRunOptions options = OptionsFor(proxy.local_address().ToString(), {});
  options.config.hardware.clock = systems::HardwareClock::kRealTime;
  options.config.hardware.watchdog_timeout = 0.100;
  options.duration = 0.4;
  const HardwareRunResult result = RunHardware(options);
  stop = true;
  serving.join();
  forwarding.join();
  ASSERT_EQ(result.summary.error, "");
  std::lock_guard lock(mutex);
  std::size_t first_damping = 0;
  for (const systems::CommandPacket& c : commands) {
    if (c.sequence < kGapStart || c.sequence >= kGapEnd) continue;
    if (c.mode == systems::CommandMode::kDamping && first_damping == 0) first_damping = c.sequence;
    if (first_damping != 0) {
      EXPECT_NE(c.mode, systems::CommandMode::kRun) << "command " << c.sequence;
    }
    if (c.mode == systems::CommandMode::kRun) {
      EXPECT_NE(c.motor_torque, (std::array<double, 6>{})) << "limp run command " << c.sequence;
    }
  }
  ASSERT_NE(first_damping, 0u);
  // The stale check counts ticks: 20 repeats, then one tick to the supervisor
  // and the block; a packet already on its way may add one.
  EXPECT_LE(first_damping - kGapStart, 25u);
  bool safe_mode = false;
  for (const systems::FaultRecord& f : result.summary.faults) {
    safe_mode = safe_mode || (f.kind == "controller_safe_mode" &&
                              f.detail.find("stale data") != std::string::npos);
  }
  EXPECT_TRUE(safe_mode);
}

// The robot at an IPv6 address ([::1]:P), with the block's default local
// address (IPv4's any, taken as IPv6's for an IPv6 robot).
TEST(HardwareRunnerTest, Ipv6Robot) {
  emulator::RobotEmulatorOptions emulator_options;
  emulator_options.bind = "[::1]:0";
  emulator::RobotEmulator robot(PlanarWalk(), emulator_options);
  std::atomic<bool> stop{false};
  std::thread serving([&] { robot.Serve(stop); });
  HardwareRunOptions options = OptionsFor(robot.address().ToString(), {});
  options.config.hardware.local = systems::MarloHardwareIoConfig{}.local;
  options.duration = 0.05;
  const HardwareRunResult result = RunHardware(options);
  stop = true;
  serving.join();
  EXPECT_EQ(result.summary.robot.rfind("[::1]:", 0), 0u);
  EXPECT_EQ(result.summary.error, "");
  EXPECT_EQ(result.summary.hardware.packets_accepted, 50u + 11u);
  EXPECT_TRUE(result.summary.stop.estop_acknowledged);
}

// The robot's program links no simulation code (libsvm comes with the
// learned policies' SVR regressor).
TEST(MarloHwBinaryTest, LinksNoSimulator) {
  const auto [status, output] = RunCommand("ldd " + kMarloHw);
  ASSERT_EQ(status, 0) << output;
  EXPECT_THAT(output, HasSubstr("libmarlo_diagrams_control"));
  for (const char* library :
       {"Simbody", "simbody", "SimTK", "nlopt", "OSMesa", "libmarlo_diagrams.so", "plants_simbody",
        "gait_design", "marlo_sim_core"}) {
    EXPECT_THAT(output, Not(HasSubstr(library))) << library;
  }
}

// Exit status: 1 when nothing could run, with a message naming the option.
TEST(MarloHwBinaryTest, BadArgumentsExitOneAndSayWhy) {
  auto [status, output] = RunCommand(kMarloHw + " --out /tmp/unused --duration -1");
  EXPECT_EQ(status, 1);
  EXPECT_THAT(output, HasSubstr("expected a number in (0, 3600] s, found -1"));
  std::tie(status, output) = RunCommand(kMarloHw + " --out /tmp/unused --speed 1e308");
  EXPECT_EQ(status, 1);
  EXPECT_THAT(output, HasSubstr("expected a number in [-2, 2] m/s, found 1e308"));
  EXPECT_THAT(output, Not(HasSubstr("000000000000")));
  std::tie(status, output) = RunCommand(kMarloHw + " --out /tmp/unused --nonsense");
  EXPECT_EQ(status, 1);
  std::tie(status, output) = RunCommand(kMarloHw + " --out /tmp/unused --policy /nonexistent.json");
  EXPECT_EQ(status, 1);
  EXPECT_THAT(output, HasSubstr("marlo-hw: --policy: no such file: /nonexistent.json"));
  std::tie(status, output) = RunCommand(kMarloHw + " --out /tmp/unused --robot 127.0.0.1:0");
  EXPECT_EQ(status, 1);
  EXPECT_THAT(output, HasSubstr("port 0 in '127.0.0.1:0' is not a port a robot can listen on"));
  std::tie(status, output) = RunCommand(kMarloHw + " --help");
  EXPECT_EQ(status, 0);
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
