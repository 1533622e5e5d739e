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
  ASSERT_EQ(block.num_input_ports(), 1);
  ASSERT_EQ(block.num_output_ports(), 2);
  EXPECT_EQ(block.GetInputPort("motor_torque").kind(), PortKind::kVector);
  EXPECT_EQ(block.GetInputPort("motor_torque").size(), kNumMotors);
  EXPECT_EQ(block.GetOutputPort("sensors").signature().type,
            std::type_index(typeid(MarloSensorMessage)));
  EXPECT_EQ(block.GetOutputPort("hardware_status").signature().type,
            std::type_index(typeid(HardwareStatus)));
  EXPECT_FALSE(block.HasDirectFeedthrough(0, 0));
  EXPECT_FALSE(block.HasDirectFeedthrough(0, 1));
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
  EXPECT_EQ(s.fault, "non-finite torque in port 'motor_torque' element left_motor_b: damping");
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
}

}  // namespace
}  // namespace marlo::systems
