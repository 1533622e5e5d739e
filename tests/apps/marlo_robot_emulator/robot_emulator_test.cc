#include "apps/marlo_robot_emulator/robot_emulator.h"

#include <gtest/gtest.h>

#include <thread>

#include "apps/marlo_sim/scenario.h"

namespace marlo::emulator {
namespace {

using systems::CommandMode;
using systems::CommandPacket;
using systems::UdpAddress;
using systems::UdpSocket;

diagrams::WalkingSimulationConfig PlanarWalk() {
  return sim::ToWalkingSimulationConfig(
      sim::LoadScenario(MARLO_SOURCE_DIR "/models/scenarios/planar_walk_0.8.yaml"));
}

// The emulator serving in a thread, and a controller socket to talk to it.
struct Served {
  explicit Served(const RobotEmulatorOptions& options)
      : emulator(PlanarWalk(), options),
        controller(UdpAddress::Parse("127.0.0.1:0")),
        thread([this] { emulator.Serve(stop); }) {}
  ~Served() { Stop(); }
  void Stop() {
    stop = true;
    if (thread.joinable()) thread.join();
  }
  systems::Decoded<systems::SensorPacket> Exchange(const CommandPacket& command) {
    controller.SendTo(systems::EncodeCommandPacket(command), emulator.address());
    auto reply = controller.Receive(std::chrono::seconds(10));
    if (!reply) return {{}, "no reply"};
    return systems::DecodeSensorPacket(reply->bytes);
  }
  RobotEmulator emulator;
  UdpSocket controller;
  std::atomic<bool> stop{false};
  std::thread thread;
};

RobotEmulatorOptions LockStepOnAnyPort() {
  RobotEmulatorOptions options;
  options.bind = "127.0.0.1:0";
  return options;
}

TEST(RobotEmulatorTest, LockStepAdvancesOncePerNewCommand) {
  Served served(LockStepOnAnyPort());
  CommandPacket command;  // the connect request: sequence 0
  const auto hello = served.Exchange(command);
  ASSERT_TRUE(hello.ok()) << hello.error;
  EXPECT_EQ(hello.packet.message.time, 0.0);
  EXPECT_EQ(hello.packet.command_sequence, 0u);
  EXPECT_EQ(hello.packet.message.sequence, 1u);  // +1 per packet, from 1

  command.sequence = 1;
  command.mode = CommandMode::kRun;
  const auto first = served.Exchange(command);
  ASSERT_TRUE(first.ok()) << first.error;
  EXPECT_DOUBLE_EQ(first.packet.message.time, 0.001);
  EXPECT_EQ(first.packet.command_sequence, 1u);
  EXPECT_EQ(first.packet.message.sequence, 2u);

  // A re-send is answered with the same state, no second period, in a
  // packet of its own (the next number).
  const auto again = served.Exchange(command);
  ASSERT_TRUE(again.ok()) << again.error;
  EXPECT_EQ(again.packet.message.sequence, 3u);
  systems::SensorPacket renumbered = again.packet;
  renumbered.message.sequence = first.packet.message.sequence;
  EXPECT_EQ(systems::EncodeSensorPacket(renumbered), systems::EncodeSensorPacket(first.packet));

  command.sequence = 2;
  command.mode = CommandMode::kDamping;
  const auto second = served.Exchange(command);
  ASSERT_TRUE(second.ok()) << second.error;
  EXPECT_DOUBLE_EQ(second.packet.message.time, 0.002);
  EXPECT_EQ(second.packet.command_sequence, 2u);

  // Garbage is counted and not answered; an old command is ignored.
  served.controller.SendTo(std::vector<std::uint8_t>{1, 2, 3}, served.emulator.address());
  command.sequence = 1;
  served.controller.SendTo(systems::EncodeCommandPacket(command), served.emulator.address());
  command.sequence = 3;
  const auto third = served.Exchange(command);
  ASSERT_TRUE(third.ok()) << third.error;
  EXPECT_EQ(third.packet.command_sequence, 3u);
  served.Stop();
  const RobotEmulatorStatistics& stats = served.emulator.statistics();
  EXPECT_EQ(stats.connects, 1u);
  EXPECT_EQ(stats.commands_applied, 3u);
  EXPECT_EQ(stats.resends_answered, 1u);
  EXPECT_EQ(stats.ignored, 1u);
  EXPECT_EQ(stats.malformed, 1u);
  EXPECT_EQ(stats.last_error, "command packet: 3 bytes, shorter than the 16-byte header");
  EXPECT_DOUBLE_EQ(served.emulator.time(), 0.003);
}

// Real time: the connect request starts the stream (one packet per period,
// +1 each, damping until a command), before any numbered command.
TEST(RobotEmulatorTest, RealTimeStreamsFromTheConnectRequest) {
  RobotEmulatorOptions options = LockStepOnAnyPort();
  options.lockstep = false;
  Served served(options);
  served.controller.SendTo(systems::EncodeCommandPacket(CommandPacket{}),
                           served.emulator.address());
  std::vector<std::uint64_t> sequences;
  for (int i = 0; i < 5; ++i) {
    auto reply = served.controller.Receive(std::chrono::seconds(10));
    ASSERT_TRUE(reply);
    const auto packet = systems::DecodeSensorPacket(reply->bytes);
    ASSERT_TRUE(packet.ok()) << packet.error;
    EXPECT_EQ(packet.packet.command_sequence, 0u);
    sequences.push_back(packet.packet.message.sequence);
  }
  EXPECT_EQ(sequences, (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
  served.Stop();
  EXPECT_GE(served.emulator.time(), 0.004);
  EXPECT_EQ(served.emulator.statistics().commands_applied, 0u);
}

// Damping opposes the joint rates the robot measures; estop applies none.
TEST(RobotEmulatorTest, DampingAndEstopIgnoreTheTorques) {
  auto run = [](CommandMode mode) {
    Served served(LockStepOnAnyPort());
    CommandPacket command;
    served.Exchange(command);
    command.mode = mode;
    command.motor_torque = {5, 5, 3, 5, 5, 3};
    systems::Decoded<systems::SensorPacket> last;
    for (std::uint64_t k = 1; k <= 20; ++k) {
      command.sequence = k;
      last = served.Exchange(command);
    }
    return last.packet.message;
  };
  const auto driven = run(CommandMode::kRun);
  const auto damped = run(CommandMode::kDamping);
  const auto off = run(CommandMode::kEstop);
  // Full torque on every motor moves the legs away from the damped and
  // unpowered runs, which differ from each other by the damping.
  EXPECT_NE(driven.motor_position, damped.motor_position);
  EXPECT_NE(damped.motor_position, off.motor_position);
  EXPECT_NE(driven.motor_position, off.motor_position);
}

TEST(RobotEmulatorTest, BadOptionsNameTheField) {
  RobotEmulatorOptions options = LockStepOnAnyPort();
  options.bind = "127.0.0.1";
  EXPECT_THROW(
      {
        try {
          RobotEmulator emulator(PlanarWalk(), options);
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(),
                       "RobotEmulatorOptions.bind: expected HOST:PORT, found '127.0.0.1'");
          throw;
        }
      },
      std::invalid_argument);
  options = LockStepOnAnyPort();
  options.damping = -1;
  EXPECT_THROW(
      {
        try {
          RobotEmulator emulator(PlanarWalk(), options);
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(), "RobotEmulatorOptions.damping must be >= 0, got -1.000000");
          throw;
        }
      },
      std::invalid_argument);
}

}  // namespace
}  // namespace marlo::emulator
