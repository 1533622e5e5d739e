#pragma once
// MarloHardwareIo: the robot behind the ports of the simulated plant. It has
// the MarloPlant's "motor_torque" input and "sensors" output, so the walking
// controller diagram is wired to it exactly as to the plant, and talks to the
// robot (or marlo-robot-emulator) over the UDP protocol of marlo_packet.h.
//
//                   +---------------------------+
//   motor_torque -->|                           |---> sensors          (MarloSensorMessage)
//   (6, motor side) |      MarloHardwareIo      |
//                   |  UDP to the robot, one    |---> hardware_status  (HardwareStatus)
//                   |  command per period       |
//                   +---------------------------+
//
// Timing is the plant's: a periodic unrestricted update every `period`,
// first at t = period, which sends the command built from the torque it
// reads at that instant and stores the sensor message it receives; the
// outputs show the stored message (no direct feedthrough). At t = 0 an
// initialization update sends the connect request and waits for the
// robot's first sensor packet, so the controller starts on real data.
//
// Clock modes:
//   kLockStep: after sending command k the update blocks until the sensor
//     packet answering it (command_sequence >= k) arrives; the robot
//     advances one period per command. Deterministic: with the emulator the
//     run is the in-process simulation's. No answer within reply_timeout,
//     after `retries` re-sends of the same command, throws (naming the
//     robot, the command and the wait): the run ends with that error.
//   kRealTime: the update never blocks: it takes the newest valid packet
//     that has arrived, then sends. The simulator's real-time pacing sets
//     the rate; the robot streams sensor packets on its own clock.
//
// Safety, in the block (whatever the controller does):
//   - torques are saturated at leg_torque_limit (motors A, B) and
//     hip_torque_limit (hips), motor side;
//   - a non-finite torque sends zero torques in damping mode;
//   - watchdog: with no valid sensor packet for watchdog_timeout (wall
//     clock), hardware_status.stale is set and commands go out in damping
//     mode (the robot damps its joints on its own encoder rates) until
//     packets come back. The controller sees the held message's sequence
//     stop changing, which its estimator reports as stale data, and the
//     supervisor switches to its own safe mode: the same in simulation.
// Received packets are accepted only from the robot's address, when they
// decode (marlo_packet.h) and when their sequence is newer than the last
// accepted one; the rest are counted in hardware_status.
//
// The socket lives in the context's scratch, opened on first use, so each
// context (a copy, a second run) has its own.

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "systems/framework/leaf_system.h"
#include "systems/hardware/marlo_packet.h"
#include "systems/hardware/udp_socket.h"
#include "systems/messages/marlo_messages.h"

namespace marlo::systems {

enum class HardwareClock { kLockStep, kRealTime };

struct MarloHardwareIoConfig {
  std::string robot = "127.0.0.1:7700";  // HOST:PORT of the robot's command socket
  std::string local = "0.0.0.0:0";       // where this block's socket binds
  double period = 1e-3;                  // s, one command per period
  HardwareClock clock = HardwareClock::kRealTime;
  double watchdog_timeout = 0.020;  // s without a valid sensor packet -> stale, damping
  double reply_timeout = 0.5;       // s, lock-step: wait per attempt for the answer
  int retries = 3;                  // lock-step: re-sends of an unanswered command
  double connect_timeout = 2.0;     // s, the initial handshake (both modes)
  double leg_torque_limit = 5.0;    // N m, motor side, motors A and B
  double hip_torque_limit = 3.0;    // N m, motor side, hip abduction
  // The wall clock of the watchdog and the latency figures; tests replace it.
  std::function<std::chrono::steady_clock::time_point()> now = std::chrono::steady_clock::now;
};

struct HardwareStatus {
  bool connected = false;  // a valid sensor packet has been accepted
  bool stale = false;      // the watchdog fired at the last update
  CommandMode last_mode = CommandMode::kDamping;
  std::string fault;       // why the last command was not kRun ("" when it was)
  std::string last_error;  // the last malformed packet's decode error
  std::uint64_t commands_sent = 0;
  std::uint64_t datagrams_received = 0;
  std::uint64_t packets_accepted = 0;
  std::uint64_t malformed = 0;     // failed to decode
  std::uint64_t out_of_order = 0;  // sequence not newer than the last accepted (duplicates too)
  std::uint64_t dropped = 0;       // sequence numbers skipped between accepted packets
  std::uint64_t foreign = 0;       // from another address than the robot's
  std::uint64_t saturated_commands = 0;
  std::uint64_t non_finite_commands = 0;
  std::uint64_t last_sensor_sequence = 0;
  std::uint64_t last_answered_command = 0;  // command_sequence of the last accepted packet
  double last_round_trip_s = 0;  // command sent -> first packet answering it (0: none yet)
  double since_last_packet_s = 0;
};

class MarloHardwareIo final : public LeafSystem {
 public:
  explicit MarloHardwareIo(const MarloHardwareIoConfig& config, std::string name = "hardware_io");
  ~MarloHardwareIo() override;

  const InputPort& motor_torque_input() const { return get_input_port(0); }
  const OutputPort& sensors_output() const { return get_output_port(0); }
  const OutputPort& hardware_status_output() const { return get_output_port(1); }
  const MarloHardwareIoConfig& config() const { return config_; }

  // The command the block sends for `torque` (saturation and the NaN guard;
  // the watchdog's damping is applied by the update). Exposed for tests.
  CommandPacket MakeCommand(const Eigen::VectorXd& torque, HardwareStatus* status) const;

 private:
  struct Link;
  struct Memory {
    MarloSensorMessage sensors;
    HardwareStatus status;
    std::uint64_t next_command = 1;
    std::int64_t last_packet_ns = 0;  // steady clock, of the last accepted packet
    std::int64_t pending_send_ns = 0;
    std::uint64_t pending_command = 0;  // the last command whose answer is awaited
  };
  Link& GetLink(const Context& context) const;
  std::int64_t NowNs() const;
  // Decodes and checks one datagram; true when it was accepted.
  bool Accept(const Datagram& datagram, Memory* memory) const;
  void Send(Link& link, const CommandPacket& command, Memory* memory) const;
  void Connect(const Context& context, State* next) const;
  void Update(const Context& context, State* next) const;

  MarloHardwareIoConfig config_;
  UdpAddress robot_, local_;
  int memory_index_ = 0;
  int link_index_ = 0;
};

}  // namespace marlo::systems
