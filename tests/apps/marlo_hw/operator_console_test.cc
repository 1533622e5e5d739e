#include "apps/marlo_hw/operator_console.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace marlo::hw {
namespace {

using ::testing::HasSubstr;

// Waits (at most 10 s: a hang, not a timing assertion) until `done`.
template <class F>
bool WaitFor(F done) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

TEST(OperatorConsoleTest, KeysFromAPseudoTerminal) {
  int master = -1, slave = -1;
  ASSERT_EQ(openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
  std::atomic<bool> quit{false};
  OperatorConsole console(0.0, &quit);
  console.StartKeyboard(slave);
  const auto type = [&](const std::string& keys, std::uint64_t total) {
    ASSERT_EQ(write(master, keys.data(), keys.size()), static_cast<ssize_t>(keys.size()));
    ASSERT_TRUE(WaitFor([&] { return console.state().keys == total; }));
  };
  type("++++", 4);  // 4 x 0.05 m/s, one key at a time (raw mode: no Enter)
  EXPECT_DOUBLE_EQ(console.Command().target_speed, 0.2);
  EXPECT_FALSE(console.Command().stop);
  EXPECT_EQ(console.Request().mode, systems::CommandMode::kRun);
  type("-d", 6);
  EXPECT_DOUBLE_EQ(console.state().speed, 0.15);
  EXPECT_TRUE(console.Command().stop);
  EXPECT_EQ(console.Request().mode, systems::CommandMode::kDamping);
  EXPECT_EQ(console.Request().kind, "operator_damping");
  type("w", 7);  // walk leaves damping
  EXPECT_FALSE(console.Command().stop);
  type("s", 8);  // stand: speed 0
  EXPECT_DOUBLE_EQ(console.Command().target_speed, 0.0);
  type("e", 9);
  EXPECT_EQ(console.Request().mode, systems::CommandMode::kEstop);
  type("w", 10);  // the e-stop latches
  EXPECT_EQ(console.Request().mode, systems::CommandMode::kEstop);
  EXPECT_TRUE(console.Command().stop);
  EXPECT_FALSE(quit.load());
  type("q", 11);
  EXPECT_TRUE(quit.load());
  console.Stop();
  close(master);
  close(slave);
}

TEST(OperatorConsoleTest, UdpOperatorMessages) {
  std::atomic<bool> quit{false};
  OperatorConsole console(0.2, &quit);
  console.StartUdp("127.0.0.1:0");
  ASSERT_TRUE(console.udp_address());
  systems::UdpSocket bridge(systems::UdpAddress::Parse("127.0.0.1:0"));
  const auto send = [&](const std::string& text, std::uint64_t handled) {
    bridge.SendTo(std::vector<std::uint8_t>(text.begin(), text.end()), *console.udp_address());
    ASSERT_TRUE(WaitFor([&] {
      const OperatorState s = console.state();
      return s.messages + s.rejected == handled;
    }));
  };
  send("MRLO-OP 1 speed 0.45", 1);
  EXPECT_DOUBLE_EQ(console.Command().target_speed, 0.45);
  send("MRLO-OP 1 damping", 2);
  EXPECT_EQ(console.Request().mode, systems::CommandMode::kDamping);
  send("MRLO-OP 1 walk", 3);
  EXPECT_EQ(console.Request().mode, systems::CommandMode::kRun);
  send("MRLO-OP 1 speed 7", 4);
  send("hello", 5);
  send("MRLO-OP 1 fly", 6);
  EXPECT_EQ(console.state().rejected, 3u);
  EXPECT_THAT(console.state().last_rejected, HasSubstr("unknown command \"fly\""));
  EXPECT_DOUBLE_EQ(console.Command().target_speed, 0.45);
  send("MRLO-OP 1 estop", 7);
  EXPECT_EQ(console.Request().mode, systems::CommandMode::kEstop);
  EXPECT_EQ(console.HandleMessage("MRLO-OP 1 speed 0.5 extra"),
            "unexpected \"extra\" after the command");
  EXPECT_EQ(console.HandleMessage("MRLO-OP 1 speed 9"),
            "speed: expected a number in [-2, 2] m/s, found \"9\"");
}

// The heading, by key and by message: OperatorCommand::target_heading (rad).
TEST(OperatorConsoleTest, HeadingFromKeysAndMessages) {
  std::atomic<bool> quit{false};
  OperatorConsole console(0.3, &quit);
  console.HandleKey('[');
  console.HandleKey('[');
  EXPECT_DOUBLE_EQ(console.state().heading_deg, 20);
  EXPECT_NEAR(console.Command().target_heading, 20 * M_PI / 180, 1e-15);
  console.HandleKey(']');
  EXPECT_DOUBLE_EQ(console.state().heading_deg, 10);
  EXPECT_EQ(console.HandleMessage("MRLO-OP 1 heading -45"), "");
  EXPECT_NEAR(console.Command().target_heading, -M_PI / 4, 1e-15);
  EXPECT_EQ(console.HandleMessage("MRLO-OP 1 heading nan"),
            "heading: expected a number in [-3600, 3600] deg, found \"nan\"");
  EXPECT_EQ(console.HandleMessage("MRLO-OP 1 heading 1e9"),
            "heading: expected a number in [-3600, 3600] deg, found \"1e9\"");
  EXPECT_NEAR(console.Command().target_heading, -M_PI / 4, 1e-15);
  EXPECT_DOUBLE_EQ(console.Command().target_speed, 0.3);
}

TEST(OperatorConsoleTest, StatusLineShowsModeSpeedFaultsAndCounters) {
  OperatorState state;
  state.speed = 0.3;
  state.heading_deg = -20;
  systems::HardwareStatus hardware;
  hardware.commands_sent = 1200;
  hardware.packets_accepted = 1190;
  hardware.last_mode = systems::CommandMode::kDamping;
  hardware.faults =
      std::make_shared<std::vector<systems::FaultRecord>>(std::vector<systems::FaultRecord>{
          {"watchdog", "x", 1.0, 0.0, systems::CommandMode::kDamping, true}});
  EXPECT_EQ(OperatorStatusLine(state, "walk", 0.28, hardware),
            "walk | v_cmd +0.30 v_meas +0.28 m/s | heading -20 deg | damping | faults 1 open: "
            "watchdog | sent 1200 acc 1190 drop 0 ooo 0 bad 0");
}

}  // namespace
}  // namespace marlo::hw
