#include "systems/hardware/marlo_hardware_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <bit>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <thread>

#include "systems/analysis/simulator.h"

namespace marlo::systems {
namespace {

using ::testing::HasSubstr;
using Bytes = std::vector<std::uint8_t>;

SensorPacket MakeSensor(std::uint64_t sequence, std::uint64_t answered) {
  SensorPacket p;
  p.command_sequence = answered;
  MarloSensorMessage& m = p.message;
  m.sequence = sequence;
  m.time = 1e-3 * static_cast<double>(sequence) + 1.0 / 3.0;
  for (int i = 0; i < kNumMotors; ++i) {
    m.motor_position[i] = 0.1 * i + static_cast<double>(sequence) / 7.0;
    m.motor_velocity[i] = -0.3 * i;
  }
  m.leg_force = {300.0 + static_cast<double>(sequence), 1.0 / 9.0};
  return p;
}

// A robot on loopback in its own thread: records every command it receives
// and answers with what the test's script returns for it.
class LoopbackRobot {
 public:
  // The script gets each command and the address it came from (the block's).
  using Script = std::function<std::vector<Bytes>(const CommandPacket&, const UdpAddress&)>;
  explicit LoopbackRobot(Script script)
      : script_(std::move(script)),
        socket_(UdpAddress::Parse("127.0.0.1:0")),
        thread_([this] { Run(); }) {}
  ~LoopbackRobot() {
    stop_ = true;
    thread_.join();
  }
  UdpAddress address() const { return socket_.local_address(); }
  std::vector<CommandPacket> commands() {
    std::lock_guard lock(mutex_);
    return commands_;
  }
  // Waits for the n-th command (not a timing assertion: 10 s is a hang).
  std::vector<CommandPacket> WaitForCommands(std::size_t n) {
    std::unique_lock lock(mutex_);
    received_.wait_for(lock, std::chrono::seconds(10), [&] { return commands_.size() >= n; });
    return commands_;
  }
  // Sends from the robot's socket to the controller last heard from.
  void Send(const Bytes& bytes) {
    std::lock_guard lock(mutex_);
    socket_.SendTo(bytes, controller_);
  }
  UdpAddress controller() {
    std::lock_guard lock(mutex_);
    return controller_;
  }

 private:
  void Run() {
    while (!stop_) {
      auto d = socket_.Receive(std::chrono::milliseconds(10));
      if (!d) continue;
      const Decoded<CommandPacket> decoded = DecodeCommandPacket(d->bytes);
      ASSERT_TRUE(decoded.ok()) << decoded.error;
      std::vector<Bytes> replies;
      {
        std::lock_guard lock(mutex_);
        commands_.push_back(decoded.packet);
        controller_ = d->from;
        replies = script_(decoded.packet, d->from);
        for (const Bytes& reply : replies) socket_.SendTo(reply, d->from);
      }
      received_.notify_all();
    }
  }
  Script script_;
  UdpSocket socket_;
  std::mutex mutex_;
  std::condition_variable received_;
  std::vector<CommandPacket> commands_;
  UdpAddress controller_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

MarloHardwareIoConfig ConfigFor(const LoopbackRobot& robot, HardwareClock clock) {
  MarloHardwareIoConfig config;
  config.robot = robot.address().ToString();
  config.local = "127.0.0.1:0";
  config.clock = clock;
  return config;
}

// The block alone under a simulator, its torque input fixed.
struct Rig {
  Rig(const MarloHardwareIoConfig& config, const Eigen::VectorXd& torque) : block(config) {
    auto context = block.CreateDefaultContext();
    block.motor_torque_input().FixValue(context.get(), torque);
    simulator = std::make_unique<Simulator>(block, std::move(context));
  }
  const HardwareStatus& status() {
    return block.hardware_status_output().Eval<HardwareStatus>(simulator->get_context());
  }
  const MarloSensorMessage& sensors() {
    return block.sensors_output().Eval<MarloSensorMessage>(simulator->get_context());
  }
  MarloHardwareIo block;
  std::unique_ptr<Simulator> simulator;
};

Eigen::VectorXd Torque(std::initializer_list<double> values) {
  Eigen::VectorXd v(kNumMotors);
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

std::vector<Bytes> AnswerWith(std::uint64_t sequence, std::uint64_t answered) {
  return {EncodeSensorPacket(MakeSensor(sequence, answered))};
}

TEST(MarloHardwareIoTest, HasThePlantsPortsAndNoFeedthrough) {
  MarloHardwareIo block(MarloHardwareIoConfig{});
  ASSERT_EQ(block.num_input_ports(), 2);
  EXPECT_EQ(block.GetInputPort("mode_request").signature().type,
            std::type_index(typeid(CommandRequest)));
  ASSERT_EQ(block.num_output_ports(), 2);
  EXPECT_EQ(block.GetInputPort("motor_torque").kind(), PortKind::kVector);
  EXPECT_EQ(block.GetInputPort("motor_torque").size(), kNumMotors);
  EXPECT_EQ(block.GetOutputPort("sensors").signature().type,
            std::type_index(typeid(MarloSensorMessage)));
  EXPECT_EQ(block.GetOutputPort("hardware_status").signature().type,
            std::type_index(typeid(HardwareStatus)));
  EXPECT_FALSE(block.HasDirectFeedthrough(0, 0));
  EXPECT_FALSE(block.HasDirectFeedthrough(0, 1));
  EXPECT_FALSE(block.HasDirectFeedthrough(1, 0));
  EXPECT_FALSE(block.HasDirectFeedthrough(1, 1));
}

TEST(MarloHardwareIoTest, BadConfigNamesTheField) {
  auto error = [](MarloHardwareIoConfig config) {
    try {
      MarloHardwareIo block(config);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  MarloHardwareIoConfig c;
  c.robot = "nonsense";
  EXPECT_EQ(error(c), "MarloHardwareIo 'hardware_io': robot: expected HOST:PORT, found 'nonsense'");
  c = {};
  c.local = "127.0.0.1:99999";
  EXPECT_EQ(error(c),
            "MarloHardwareIo 'hardware_io': local: port '99999' in '127.0.0.1:99999' is not a "
            "number in 0-65535");
  c = {};
  c.watchdog_timeout = 0;
  EXPECT_EQ(error(c),
            "MarloHardwareIo 'hardware_io': watchdog_timeout must be a finite number > 0, got "
            "0.000000");
  c = {};
  c.period = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(error(c), HasSubstr("period must be a finite number > 0"));
  c = {};
  c.hip_torque_limit = -3;
  EXPECT_THAT(error(c), HasSubstr("hip_torque_limit must be a finite number > 0"));
  c = {};
  c.retries = -1;
  EXPECT_EQ(error(c), "MarloHardwareIo 'hardware_io': retries must be >= 0, got -1");
  c = {};
  c.robot = "127.0.0.1:0";
  EXPECT_EQ(error(c),
            "MarloHardwareIo 'hardware_io': robot: port 0 in '127.0.0.1:0' is not a port a "
            "robot can listen on (1-65535)");
}

TEST(MarloHardwareIoTest, MakeCommandSaturatesLegsAndHipsAtTheirLimits) {
  MarloHardwareIo block(MarloHardwareIoConfig{});
  HardwareStatus status;
  CommandPacket c = block.MakeCommand(Torque({4.0, -6.0, 3.5, 5.0, 100.0, -3.0}), &status);
  EXPECT_EQ(c.mode, CommandMode::kRun);
  EXPECT_EQ(c.motor_torque, (std::array<double, 6>{4.0, -5.0, 3.0, 5.0, 5.0, -3.0}));
  EXPECT_EQ(status.saturated_commands, 1u);
  c = block.MakeCommand(Torque({1, 2, 3, -4, -5, -3}), &status);
  EXPECT_EQ(c.motor_torque, (std::array<double, 6>{1, 2, 3, -4, -5, -3}));
  EXPECT_EQ(status.saturated_commands, 1u);  // within the limits: not counted
}

// Lock-step: one command per period, each answered before the update ends;
// the controller's torque goes out saturated and the answer is the output.
TEST(MarloHardwareIoTest, LockStepSendsEachCommandAndOutputsItsAnswer) {
  LoopbackRobot robot([](const CommandPacket& c, const UdpAddress&) {
    return AnswerWith(100 + c.sequence, c.sequence);
  });
  Rig rig(ConfigFor(robot, HardwareClock::kLockStep), Torque({1, -2, 0.5, 7, -9, -4}));
  rig.simulator->Initialize();
  EXPECT_EQ(rig.sensors().sequence, 100u);  // the connect request's answer, before any update
  rig.simulator->AdvanceTo(0.0105);         // updates at 1, 2, ..., 10 ms

  const std::vector<CommandPacket> commands = robot.commands();
  ASSERT_EQ(commands.size(), 11u);
  EXPECT_EQ(commands[0].sequence, 0u);  // the connect request
  EXPECT_EQ(commands[0].mode, CommandMode::kDamping);
  EXPECT_EQ(commands[0].motor_torque, (std::array<double, 6>{}));
  for (std::uint64_t k = 1; k <= 10; ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(commands[k].sequence, k);
    EXPECT_EQ(commands[k].sensor_sequence, 100 + k - 1);
    EXPECT_EQ(commands[k].mode, CommandMode::kRun);
    EXPECT_EQ(commands[k].motor_torque, (std::array<double, 6>{1, -2, 0.5, 5, -5, -3}));
  }
  const MarloSensorMessage expected = MakeSensor(110, 10).message;
  const MarloSensorMessage& got = rig.sensors();
  EXPECT_EQ(got.sequence, 110u);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(got.time), std::bit_cast<std::uint64_t>(expected.time));
  EXPECT_EQ(got.motor_position, expected.motor_position);
  EXPECT_EQ(got.leg_force, expected.leg_force);
  const HardwareStatus& s = rig.status();
  EXPECT_TRUE(s.connected);
  EXPECT_FALSE(s.stale);
  EXPECT_EQ(s.commands_sent, 11u);
  EXPECT_EQ(s.packets_accepted, 11u);
  EXPECT_EQ(s.saturated_commands, 10u);
  EXPECT_EQ(s.malformed + s.out_of_order + s.dropped + s.foreign, 0u);
  EXPECT_EQ(s.last_answered_command, 10u);
  EXPECT_EQ(s.last_mode, CommandMode::kRun);
  EXPECT_GT(s.last_round_trip_s, 0.0);
  EXPECT_EQ(s.fault, "");
}

TEST(MarloHardwareIoTest, NonFiniteTorqueSendsZeroTorqueInDamping) {
  LoopbackRobot robot(
      [](const CommandPacket& c, const UdpAddress&) { return AnswerWith(c.sequence, c.sequence); });
  Rig rig(ConfigFor(robot, HardwareClock::kLockStep),
          Torque({1, 1, 0, 1, std::numeric_limits<double>::quiet_NaN(), 0}));
  rig.simulator->Initialize();
  rig.simulator->AdvanceTo(0.0035);
  const std::vector<CommandPacket> commands = robot.commands();
  ASSERT_EQ(commands.size(), 4u);
  for (std::size_t k = 1; k < commands.size(); ++k) {
    EXPECT_EQ(commands[k].mode, CommandMode::kDamping);
    EXPECT_EQ(commands[k].motor_torque, (std::array<double, 6>{}));
  }
  const HardwareStatus& s = rig.status();
  EXPECT_EQ(s.non_finite_commands, 3u);
  EXPECT_EQ(s.last_mode, CommandMode::kDamping);
  EXPECT_EQ(s.fault,
            "non_finite_torque: non-finite torque in port 'motor_torque' element left_motor_b: "
            "damping");
}

// Around the answers the robot also sends a duplicate, an old packet, a
// corrupt one, a packet from a stranger and skips sequence numbers: only
// the answers are taken, and each of the others is counted.
TEST(MarloHardwareIoTest, LockStepDropsAndCountsBadPackets) {
  UdpSocket stranger(UdpAddress::Parse("127.0.0.1:0"));
  const auto sequence_of = [](std::uint64_t k) { return k < 7 ? k : k + 2; };
  LoopbackRobot robot([&](const CommandPacket& c, const UdpAddress& block) {
    std::vector<Bytes> out;
    const std::uint64_t k = c.sequence;
    if (k == 3) out.push_back(EncodeSensorPacket(MakeSensor(sequence_of(2), 2)));  // duplicate
    if (k == 4) {
      Bytes corrupt = EncodeSensorPacket(MakeSensor(99, 4));
      corrupt[40] ^= 0xFF;
      out.push_back(corrupt);
    }
    if (k == 5) out.push_back(EncodeSensorPacket(MakeSensor(1, 1)));  // old
    if (k == 6) {
      stranger.SendTo(EncodeSensorPacket(MakeSensor(1000, 6)), block);
    }
    out.push_back(EncodeSensorPacket(MakeSensor(sequence_of(k), k)));
    return out;
  });
  Rig rig(ConfigFor(robot, HardwareClock::kLockStep), Torque({0, 0, 0, 0, 0, 0}));
  rig.simulator->Initialize();
  rig.simulator->AdvanceTo(0.0085);  // commands 1..8

  const HardwareStatus& s = rig.status();
  EXPECT_EQ(s.commands_sent, 9u);
  EXPECT_EQ(s.packets_accepted, 9u);  // the answers to the connect request and commands 1..8
  EXPECT_EQ(s.datagrams_received, 13u);
  EXPECT_EQ(s.out_of_order, 2u);  // the duplicate and the old packet
  EXPECT_EQ(s.malformed, 1u);
  EXPECT_THAT(s.last_error, HasSubstr("sensor packet: payload_crc32 is 0x"));
  EXPECT_EQ(s.foreign, 1u);
  EXPECT_EQ(s.dropped, 2u);  // 6 -> 9
  EXPECT_EQ(rig.sensors().sequence, 10u);
  EXPECT_EQ(s.last_sensor_sequence, 10u);
}

TEST(MarloHardwareIoTest, LockStepWithoutAnAnswerReSendsThenThrows) {
  LoopbackRobot robot([](const CommandPacket& c, const UdpAddress&) {
    return c.sequence == 0 ? AnswerWith(0, 0) : std::vector<Bytes>{};
  });
  MarloHardwareIoConfig config = ConfigFor(robot, HardwareClock::kLockStep);
  config.reply_timeout = 0.05;
  config.retries = 1;
  Rig rig(config, Torque({0, 0, 0, 0, 0, 0}));
  rig.simulator->Initialize();
  EXPECT_THAT([&] { rig.simulator->AdvanceTo(0.0015); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::StrEq(
                  "MarloHardwareIo 'hardware_io' (lock-step): no sensor packet from " +
                  robot.address().ToString() +
                  " answering command 1 at t = 0.001000 s after 2 attempts of 0.05 s")));
  const std::vector<CommandPacket> commands = robot.WaitForCommands(3);
  ASSERT_EQ(commands.size(), 3u);
  EXPECT_EQ(commands[1].sequence, 1u);
  EXPECT_EQ(commands[2].sequence, 1u);  // the re-send keeps the sequence
}

TEST(MarloHardwareIoTest, ConnectWithoutARobotThrows) {
  LoopbackRobot robot([](const CommandPacket&, const UdpAddress&) {
    Bytes corrupt = EncodeSensorPacket(MakeSensor(0, 0));
    corrupt[0] = 'X';
    return std::vector<Bytes>{corrupt};
  });
  MarloHardwareIoConfig config = ConfigFor(robot, HardwareClock::kRealTime);
  config.connect_timeout = 0.2;
  Rig rig(config, Torque({0, 0, 0, 0, 0, 0}));
  EXPECT_THAT([&] { rig.simulator->Initialize(); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::StrEq(
                  "MarloHardwareIo 'hardware_io': no valid sensor packet from " +
                  robot.address().ToString() +
                  " within 0.2 s of the connect request (is the robot or marlo-robot-emulator "
                  "running there?); last error: sensor packet: magic is 0x4F4C5258, expected "
                  "0x4F4C524D (\"MRLO\")")));
  EXPECT_EQ(robot.WaitForCommands(2).size(), 2u);  // one connect request per 100 ms
}

// Real time, on a test clock: the watchdog fires when the sensor data is
// older than its timeout, commands go out in damping, and the first fresh
// packet brings the run mode back. The newest packet that has arrived wins.
TEST(MarloHardwareIoTest, RealTimeWatchdogDampsUntilPacketsReturn) {
  LoopbackRobot robot([](const CommandPacket& c, const UdpAddress&) {
    return c.sequence == 0 ? AnswerWith(0, 0) : std::vector<Bytes>{};
  });
  std::atomic<std::int64_t> now_ns{1'000'000'000};
  MarloHardwareIoConfig config = ConfigFor(robot, HardwareClock::kRealTime);
  config.watchdog_timeout = 0.020;
  config.now = [&] {
    return std::chrono::steady_clock::time_point(std::chrono::nanoseconds(now_ns.load()));
  };
  std::vector<FaultRecord> ended;
  config.on_fault_end = [&](const FaultRecord& f) { ended.push_back(f); };
  Rig rig(config, Torque({1, 1, 1, 1, 1, 1}));
  rig.simulator->Initialize();
  ASSERT_TRUE(rig.status().connected);

  now_ns += 10'000'000;  // 10 ms after the packet
  rig.simulator->AdvanceTo(0.0015);
  EXPECT_FALSE(rig.status().stale);
  EXPECT_DOUBLE_EQ(rig.status().since_last_packet_s, 0.010);
  std::vector<CommandPacket> commands = robot.WaitForCommands(2);
  ASSERT_EQ(commands.size(), 2u);
  EXPECT_EQ(commands[1].mode, CommandMode::kRun);
  EXPECT_EQ(commands[1].motor_torque, (std::array<double, 6>{1, 1, 1, 1, 1, 1}));

  now_ns += 15'000'000;  // 25 ms
  rig.simulator->AdvanceTo(0.0025);
  EXPECT_TRUE(rig.status().stale);
  EXPECT_EQ(rig.status().last_mode, CommandMode::kDamping);
  EXPECT_EQ(rig.status().fault, "watchdog: no valid sensor packet from " +
                                    robot.address().ToString() + " for 0.025 s: damping");
  commands = robot.WaitForCommands(3);
  ASSERT_EQ(commands.size(), 3u);
  EXPECT_EQ(commands[2].mode, CommandMode::kDamping);
  EXPECT_EQ(commands[2].motor_torque, (std::array<double, 6>{}));

  // Fresh packets, one late: the newest valid one is taken.
  for (std::uint64_t sequence : {1, 2, 5, 4}) robot.Send(AnswerWith(sequence, 2).front());
  // Loopback delivers within sendto(); the pause only guards a loaded machine.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  now_ns += 1'000'000;
  rig.simulator->AdvanceTo(0.0035);
  const HardwareStatus& s = rig.status();
  EXPECT_FALSE(s.stale);
  EXPECT_EQ(s.last_mode, CommandMode::kRun);
  EXPECT_EQ(s.fault, "");
  EXPECT_EQ(rig.sensors().sequence, 5u);
  EXPECT_EQ(s.dropped, 2u);       // 3 and 4 skipped by 5 ...
  EXPECT_EQ(s.out_of_order, 1u);  // ... and 4 came after it
  commands = robot.WaitForCommands(4);
  ASSERT_EQ(commands.size(), 4u);
  EXPECT_EQ(commands[3].mode, CommandMode::kRun);
  EXPECT_EQ(commands[3].sensor_sequence, 5u);

  // The short trip is in the history and was reported once, when it ended.
  ASSERT_TRUE(s.faults);
  ASSERT_EQ(s.faults->size(), 1u);
  const FaultRecord& f = s.faults->front();
  EXPECT_EQ(f.kind, "watchdog");
  EXPECT_DOUBLE_EQ(f.start_s, 0.002);
  EXPECT_DOUBLE_EQ(f.duration_s, 0.001);
  EXPECT_EQ(f.commanded, CommandMode::kDamping);
  EXPECT_FALSE(f.open);
  EXPECT_EQ(f.detail, "no valid sensor packet from " + robot.address().ToString() + " for 0.025 s");
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].kind, "watchdog");
  EXPECT_DOUBLE_EQ(ended[0].duration_s, 0.001);
}

// The controller's safe mode (the supervisor not walking: the hardware
// diagram's HardwareModeRequest) goes out as damping, never as the
// tracker's zero-torque run commands, and an e-stop request as estop.
TEST(MarloHardwareIoTest, ModeRequestOverridesTheTorques) {
  LoopbackRobot robot([](const CommandPacket& c, const UdpAddress&) {
    return AnswerWith(c.sequence + 1, c.sequence);
  });
  Rig rig(ConfigFor(robot, HardwareClock::kLockStep), Torque({0, 0, 0, 0, 0, 0}));
  Context& context = rig.simulator->get_mutable_context();
  rig.block.mode_request_input().FixValue(
      &context, CommandRequest{CommandMode::kDamping, "controller_safe_mode",
                               "stale data in port 'sensors'"});
  rig.simulator->Initialize();
  rig.simulator->AdvanceTo(0.0025);
  EXPECT_EQ(rig.status().fault, "controller_safe_mode: stale data in port 'sensors': damping");
  rig.block.mode_request_input().FixValue(&context, CommandRequest{});
  rig.simulator->AdvanceTo(0.0035);
  rig.block.mode_request_input().FixValue(
      &context, CommandRequest{CommandMode::kEstop, "operator_estop", "key e"});
  rig.simulator->AdvanceTo(0.0045);
  const std::vector<CommandPacket> commands = robot.commands();
  ASSERT_EQ(commands.size(), 5u);
  EXPECT_EQ(commands[1].mode, CommandMode::kDamping);
  EXPECT_EQ(commands[2].mode, CommandMode::kDamping);
  EXPECT_EQ(commands[3].mode, CommandMode::kRun);
  EXPECT_EQ(commands[4].mode, CommandMode::kEstop);
  const HardwareStatus& s = rig.status();
  EXPECT_EQ(s.damping_commands, 2u);
  EXPECT_EQ(s.estop_commands, 1u);
  ASSERT_TRUE(s.faults);
  ASSERT_EQ(s.faults->size(), 2u);
  EXPECT_EQ((*s.faults)[0].kind, "controller_safe_mode");
  EXPECT_DOUBLE_EQ((*s.faults)[0].start_s, 0.001);
  EXPECT_DOUBLE_EQ((*s.faults)[0].duration_s, 0.002);
  EXPECT_EQ((*s.faults)[1].kind, "operator_estop");
  EXPECT_EQ((*s.faults)[1].commanded, CommandMode::kEstop);
  EXPECT_TRUE((*s.faults)[1].open);
}

TEST(SensorPlausibilityTest, NamesTheFieldAndTheLimit) {
  SensorLimits limits;
  limits.motor_position_min.fill(-2);
  limits.motor_position_max.fill(2);
  MarloSensorMessage m;
  m.time = 1;
  EXPECT_EQ(CheckSensorPlausibility(m, limits, 0.5), "");
  EXPECT_EQ(CheckSensorPlausibility(m, limits, 1.0), "");  // an answer without a step
  MarloSensorMessage bad = m;
  bad.imu_orientation = {0, 0, 0, 0};
  EXPECT_EQ(CheckSensorPlausibility(bad, limits, 0.5),
            "imu_orientation has norm 0, outside 1 +- 0.05");
  bad.imu_orientation = {1e300, 1e300, 0, 0};
  EXPECT_EQ(CheckSensorPlausibility(bad, limits, 0.5),
            "imu_orientation has norm inf, outside 1 +- 0.05");
  bad = m;
  bad.imu_angular_velocity[1] = 1e300;
  EXPECT_EQ(CheckSensorPlausibility(bad, limits, 0.5),
            "imu_angular_velocity[1] is 1e+300 rad/s, beyond +-50");
  bad = m;
  bad.imu_linear_acceleration[2] = -3000;
  EXPECT_EQ(CheckSensorPlausibility(bad, limits, 0.5),
            "imu_linear_acceleration[2] is -3000 m/s^2, beyond +-2000");
  bad = m;
  bad.motor_velocity[4] = 500;
  EXPECT_EQ(CheckSensorPlausibility(bad, limits, 0.5),
            "motor_velocity[4] is 500 rad/s, beyond +-100");
  bad = m;
  bad.motor_position[3] = 2.5;
  EXPECT_EQ(CheckSensorPlausibility(bad, limits, 0.5),
            "motor_position[3] (left_motor_a) is 2.5 rad, outside [-2, 2]");
  bad = m;
  bad.leg_force[1] = 1e6;
  EXPECT_EQ(CheckSensorPlausibility(bad, limits, 0.5),
            "leg_force[1] is 1e+06 N, outside [-50000, 50000]");
  EXPECT_EQ(CheckSensorPlausibility(m, limits, 1.5), "time went back from 1.5 s to 1 s");
}

// Implausible answers are not passed on and the next command damps; a
// plausible one brings the run back.
TEST(MarloHardwareIoTest, ImplausibleSensorPacketsDamp) {
  LoopbackRobot robot([](const CommandPacket& c, const UdpAddress&) {
    SensorPacket p = MakeSensor(c.sequence + 1, c.sequence);
    switch (c.sequence) {
      case 2:
        p.message.imu_orientation = {0, 0, 0, 0};
        break;
      case 3:
        p.message.imu_orientation = {1e300, 1e300, 1e300, 1e300};
        break;
      case 4:
        p.message.imu_angular_velocity = {1e300, 0, 0};
        break;
      case 6:
        p.message.motor_position[0] = 1e3;
        break;
      case 7:
        p.message.leg_force[0] = 1e6;
        break;
      case 8:
        p.message.time = 0;
        break;
    }
    return std::vector<Bytes>{EncodeSensorPacket(p)};
  });
  MarloHardwareIoConfig config = ConfigFor(robot, HardwareClock::kLockStep);
  config.limits.motor_position_min.fill(-100);
  config.limits.motor_position_max.fill(100);
  Rig rig(config, Torque({5, 5, 3, 5, 5, 3}));
  rig.simulator->Initialize();
  rig.simulator->AdvanceTo(0.0105);  // commands 1..10
  const std::vector<CommandPacket> commands = robot.commands();
  ASSERT_EQ(commands.size(), 11u);
  for (std::uint64_t k = 1; k <= 10; ++k) {
    SCOPED_TRACE(k);
    // Command k follows the answer to command k - 1.
    const bool after_bad = k - 1 >= 2 && k - 1 != 5 && k - 1 <= 8;
    EXPECT_EQ(commands[k].mode, after_bad ? CommandMode::kDamping : CommandMode::kRun);
    if (after_bad) {
      EXPECT_EQ(commands[k].motor_torque, (std::array<double, 6>{}));
    }
  }
  const HardwareStatus& s = rig.status();
  EXPECT_EQ(s.implausible, 6u);
  EXPECT_EQ(s.packets_accepted, 5u);  // the connect reply and the answers to 1, 5, 9, 10
  EXPECT_EQ(s.malformed + s.out_of_order + s.dropped, 0u);
  EXPECT_EQ(rig.sensors().sequence, 11u);
  EXPECT_EQ(s.last_error, "implausible sensor packet 9: time went back from 0.339333 s to 0 s");
  ASSERT_TRUE(s.faults);
  ASSERT_EQ(s.faults->size(), 2u);  // 3..5 and 7..9, each one fault
  EXPECT_EQ((*s.faults)[0].kind, "implausible");
  EXPECT_EQ((*s.faults)[0].detail,
            "sensor packet 3: imu_orientation has norm 0, outside 1 +- 0.05");
  EXPECT_DOUBLE_EQ((*s.faults)[0].duration_s, 0.003);
  EXPECT_FALSE((*s.faults)[1].open);
}

// A robot that restarts (its sequence back to 1, answering the newest
// command) is taken up: no timeout, damping for restart_hold, then run;
// the controller's sequence and time go on.
TEST(MarloHardwareIoTest, LockStepTakesUpARestartedRobot) {
  LoopbackRobot robot([](const CommandPacket& c, const UdpAddress&) {
    const std::uint64_t k = c.sequence;
    SensorPacket p = MakeSensor(k <= 5 ? 100 + k : k - 5, k);
    if (k > 5) p.message.time = 1e-3 * static_cast<double>(k - 5);  // its clock restarted too
    return std::vector<Bytes>{EncodeSensorPacket(p)};
  });
  MarloHardwareIoConfig config = ConfigFor(robot, HardwareClock::kLockStep);
  config.restart_hold = 0.0025;
  Rig rig(config, Torque({1, 1, 1, 1, 1, 1}));
  rig.simulator->Initialize();
  const double before = MakeSensor(105, 5).message.time;
  rig.simulator->AdvanceTo(0.0055);
  EXPECT_EQ(rig.sensors().sequence, 105u);
  rig.simulator->AdvanceTo(0.0105);  // commands 6..10: the robot's packets 1..5
  const HardwareStatus& s = rig.status();
  EXPECT_EQ(s.restarts, 1u);
  EXPECT_EQ(s.out_of_order, 0u);
  EXPECT_EQ(s.last_sensor_sequence, 5u);
  EXPECT_EQ(rig.sensors().sequence, 110u);
  EXPECT_DOUBLE_EQ(rig.sensors().time, before + 5e-3);
  const std::vector<CommandPacket> commands = robot.commands();
  ASSERT_EQ(commands.size(), 11u);
  EXPECT_EQ(commands[6].mode, CommandMode::kRun);      // sent before the restart was seen
  EXPECT_EQ(commands[7].mode, CommandMode::kDamping);  // the hold: 7 and 8 ms
  EXPECT_EQ(commands[8].mode, CommandMode::kDamping);
  EXPECT_EQ(commands[9].mode, CommandMode::kRun);
  ASSERT_TRUE(s.faults);
  ASSERT_EQ(s.faults->size(), 1u);
  EXPECT_EQ((*s.faults)[0].kind, "robot_restart");
  EXPECT_THAT((*s.faults)[0].detail, HasSubstr("sensor sequence went back from 105 to 1"));
}

// Real time: the restarted robot's stream is taken up (not counted out of
// order to the end).
TEST(MarloHardwareIoTest, RealTimeTakesUpARestartedRobot) {
  LoopbackRobot robot([](const CommandPacket& c, const UdpAddress&) {
    return c.sequence == 0 ? AnswerWith(500, 0) : std::vector<Bytes>{};
  });
  std::atomic<std::int64_t> now_ns{1'000'000'000};
  MarloHardwareIoConfig config = ConfigFor(robot, HardwareClock::kRealTime);
  config.restart_hold = 0.0015;
  config.now = [&] {
    return std::chrono::steady_clock::time_point(std::chrono::nanoseconds(now_ns.load()));
  };
  Rig rig(config, Torque({1, 1, 1, 1, 1, 1}));
  rig.simulator->Initialize();
  robot.WaitForCommands(1);
  for (std::uint64_t k = 1; k <= 6; ++k) {
    // The restarted robot answers the block's newest command with 1, 2, ...
    robot.Send(EncodeSensorPacket(MakeSensor(k, k == 1 ? 1 : k - 1)));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    now_ns += 1'000'000;
    rig.simulator->AdvanceTo(1e-3 * static_cast<double>(k) + 5e-4);
  }
  const HardwareStatus& s = rig.status();
  EXPECT_EQ(s.restarts, 1u);
  EXPECT_EQ(s.out_of_order, 0u);
  EXPECT_EQ(s.packets_accepted, 7u);
  EXPECT_FALSE(s.stale);
  EXPECT_EQ(s.last_mode, CommandMode::kRun);
  EXPECT_EQ(rig.sensors().sequence, 506u);
}

// After a lock-step timeout the status has everything the failing update
// sent and received; SafeStop still damps, then sends estop.
TEST(MarloHardwareIoTest, LockStepTimeoutKeepsItsCountersAndStopsSafely) {
  LoopbackRobot robot([](const CommandPacket& c, const UdpAddress&) {
    if (c.sequence <= 2) return AnswerWith(c.sequence + 1, c.sequence);
    if (c.sequence == 3) return AnswerWith(1, 0);  // old: counted out of order
    return std::vector<Bytes>{};
  });
  MarloHardwareIoConfig config = ConfigFor(robot, HardwareClock::kLockStep);
  config.reply_timeout = 0.02;
  config.retries = 1;
  std::vector<std::string> ended;
  config.on_fault_end = [&](const FaultRecord& f) { ended.push_back(f.kind); };
  Rig rig(config, Torque({1, 1, 1, 1, 1, 1}));
  rig.simulator->Initialize();
  EXPECT_THROW(rig.simulator->AdvanceTo(0.0035), std::runtime_error);
  Context& context = rig.simulator->get_mutable_context();
  HardwareStatus s = rig.block.CurrentStatus(context);
  EXPECT_EQ(s.commands_sent, 5u);  // connect, 1, 2, 3 and its re-send
  EXPECT_EQ(s.out_of_order, 2u);   // the old packet, after 3 and after its re-send
  EXPECT_EQ(s.datagrams_received, 5u);
  ASSERT_TRUE(s.faults);
  EXPECT_EQ(s.faults->back().kind, "lockstep_timeout");

  const SafeStopReport report = rig.block.SafeStop(&context, 0.003, "lock-step timeout", 2);
  EXPECT_EQ(report.damping_commands, 3u);
  EXPECT_EQ(report.estop_commands, 2u);
  EXPECT_FALSE(report.estop_acknowledged);
  EXPECT_EQ(report.error, "");
  const std::vector<CommandPacket> commands = robot.WaitForCommands(10);
  ASSERT_EQ(commands.size(), 10u);
  for (std::size_t k = 5; k < 8; ++k) {
    EXPECT_EQ(commands[k].mode, CommandMode::kDamping);
    EXPECT_EQ(commands[k].sequence, k - 1);  // new numbers after the failed 3
  }
  EXPECT_EQ(commands[8].mode, CommandMode::kEstop);
  EXPECT_EQ(commands[9].mode, CommandMode::kEstop);
  s = rig.block.CurrentStatus(context);
  EXPECT_EQ(s.commands_sent, 10u);
  EXPECT_EQ(s.last_mode, CommandMode::kEstop);
  EXPECT_EQ(s.faults->back().kind, "stop");
  EXPECT_FALSE(s.faults->back().open);
  EXPECT_EQ(ended, (std::vector<std::string>{"lockstep_timeout", "stop"}));
}

TEST(MarloHardwareIoTest, SafeStopAfterARunDampsThenEstopsAndIsAnswered) {
  LoopbackRobot robot([](const CommandPacket& c, const UdpAddress&) {
    return AnswerWith(c.sequence + 1, c.sequence);
  });
  Rig rig(ConfigFor(robot, HardwareClock::kLockStep), Torque({5, 5, 3, 5, 5, 3}));
  rig.simulator->Initialize();
  rig.simulator->AdvanceTo(0.0035);
  const SafeStopReport report =
      rig.block.SafeStop(&rig.simulator->get_mutable_context(), 0.004, "end of the run");
  EXPECT_EQ(report.damping_commands, 4u);
  EXPECT_EQ(report.estop_commands, 1u);
  EXPECT_TRUE(report.estop_acknowledged);
  const std::vector<CommandPacket> commands = robot.commands();
  ASSERT_EQ(commands.size(), 9u);
  EXPECT_EQ(commands[3].mode, CommandMode::kRun);
  for (std::size_t k = 4; k < 8; ++k) {
    EXPECT_EQ(commands[k].mode, CommandMode::kDamping);
    EXPECT_EQ(commands[k].motor_torque, (std::array<double, 6>{}));
  }
  EXPECT_EQ(commands[8].mode, CommandMode::kEstop);
  EXPECT_EQ(commands[8].sequence, 8u);
}

}  // namespace
}  // namespace marlo::systems
