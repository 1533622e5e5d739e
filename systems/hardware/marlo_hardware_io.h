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
// Safety, in the block (whatever the controller does), one rule: every
// fault sends damping commands (the robot damps its joints on its own
// encoder rates), never zero-torque run commands nor old torques:
//   - torques are saturated at leg_torque_limit (motors A, B) and
//     hip_torque_limit (hips), motor side;
//   - a non-finite torque (fault non_finite_torque);
//   - watchdog (real time): no plausible sensor packet for watchdog_timeout
//     (wall clock) sets hardware_status.stale (fault watchdog);
//   - a sensor packet that decodes but is implausible (SensorLimits: the
//     quaternion's norm, rates, accelerations, motor angles against the
//     joint ranges, leg forces, the robot's time going back) is not passed
//     on; the fault (implausible) lasts until a plausible packet arrives;
//   - the optional input mode_request (CommandRequest): the controller's
//     safe mode (fault controller_safe_mode) or the operator's damping or
//     e-stop (operator_damping, operator_estop: estop commands);
//   - a robot that restarted (see below) is damped for restart_hold.
// Each fault is kept in hardware_status.faults (kind, start, duration, what
// was commanded); on_fault_end is called when one ends. The controller sees
// the held message's sequence stop changing, which its estimator reports as
// stale data: the same in simulation.
// Received packets are accepted only from the robot's address, when they
// decode (marlo_packet.h) and when their sequence is newer than the last
// accepted one; the rest are counted in hardware_status.
// Restart: a packet whose sequence is not newer than the last accepted one
// but which answers a newer command than any accepted packet did
// (command_sequence above hardware_status.last_answered_command) comes from
// a robot that started again: an old or duplicated packet cannot answer a
// command newer than the newest answer. The block takes it up (fault
// robot_restart, restarts += 1) and, so that the controller's view keeps
// going forward, shifts the robot's sequence and time: the message on
// `sensors` continues from the last one (+1, + period).
// SafeStop() is the way out of every run: damping commands for a while,
// then estop.
//
// The socket lives in the context's scratch, opened on first use, so each
// context (a copy, a second run) has its own.

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "systems/framework/leaf_system.h"
#include "systems/hardware/marlo_packet.h"
#include "systems/hardware/udp_socket.h"
#include "systems/messages/marlo_messages.h"

namespace marlo::systems {

enum class HardwareClock { kLockStep, kRealTime };

// What a sensor packet may say and still be believed. Defaults: the IMU's
// and the robot's physical ranges, wide enough for impacts; motor angles
// are unchecked until set (the hardware diagram sets them from the URDF's
// joint ranges).
struct SensorLimits {
  double quaternion_norm_tolerance = 0.05;            // | |q| - 1 |
  double max_angular_rate = 50;                       // rad/s, each IMU axis
  double max_linear_acceleration = 2000;              // m/s^2, each IMU axis
  double max_motor_velocity = 100;                    // rad/s, joint side
  std::array<double, kNumMotors> motor_position_min;  // rad, joint side
  std::array<double, kNumMotors> motor_position_max;
  // N; the emulated plant's estimate reaches -12,500 N as a falling robot
  // lands (measured), which is no sensor fault.
  double min_leg_force = -50000;
  double max_leg_force = 50000;
  SensorLimits() {
    motor_position_min.fill(-std::numeric_limits<double>::infinity());
    motor_position_max.fill(std::numeric_limits<double>::infinity());
  }
};

// Why "message" is implausible ("" when it is plausible). `previous_time`:
// the robot's time of the last accepted packet (NaN: none).
std::string CheckSensorPlausibility(const MarloSensorMessage& message, const SensorLimits& limits,
                                    double previous_time);

// A fault: why commands were not the controller's run commands.
struct FaultRecord {
  std::string kind;  // watchdog, implausible, non_finite_torque, controller_safe_mode,
                     // operator_damping, operator_estop, robot_restart, lockstep_timeout, stop
  std::string detail;
  double start_s = 0;     // controller time of the first command it changed
  double duration_s = 0;  // to the first command after it (or to now, while open)
  CommandMode commanded = CommandMode::kDamping;
  bool open = true;
};

// What the controller side asks of the block (input mode_request): kRun
// passes the torques; kDamping or kEstop overrides them, with `reason`.
struct CommandRequest {
  CommandMode mode = CommandMode::kRun;
  std::string kind;  // controller_safe_mode, operator_damping, operator_estop
  std::string reason;
};

struct MarloHardwareIoConfig {
  std::string robot = "127.0.0.1:7700";  // HOST:PORT of the robot's command socket
  std::string local = "0.0.0.0:0";  // where this block's socket binds ([::]:0 for an IPv6 robot)
  double period = 1e-3;             // s, one command per period
  HardwareClock clock = HardwareClock::kRealTime;
  double watchdog_timeout = 0.020;  // s without a valid sensor packet -> stale, damping
  double reply_timeout = 0.5;       // s, lock-step: wait per attempt for the answer
  int retries = 3;                  // lock-step: re-sends of an unanswered command
  double connect_timeout = 2.0;     // s, the initial handshake (both modes)
  double leg_torque_limit = 5.0;    // N m, motor side, motors A and B
  double hip_torque_limit = 3.0;    // N m, motor side, hip abduction
  double restart_hold = 1.0;        // s of damping after the robot restarted
  SensorLimits limits;
  // Called when a fault ends (and by SafeStop for those still open).
  std::function<void(const FaultRecord&)> on_fault_end;
  // Called at the start of every periodic update (the loop's timing).
  std::function<void()> on_update;
  // The wall clock of the watchdog and the latency figures; tests replace it.
  std::function<std::chrono::steady_clock::time_point()> now = std::chrono::steady_clock::now;
};

struct HardwareStatus {
  bool connected = false;  // a valid sensor packet has been accepted
  bool stale = false;      // the watchdog fired at the last update
  CommandMode last_mode = CommandMode::kDamping;
  std::string fault;       // why the last command was not kRun ("" when it was)
  std::string last_error;  // the last malformed or implausible packet's error
  std::uint64_t commands_sent = 0;
  std::uint64_t datagrams_received = 0;
  std::uint64_t packets_accepted = 0;
  std::uint64_t malformed = 0;     // failed to decode
  std::uint64_t implausible = 0;   // decoded, in order, but outside SensorLimits
  std::uint64_t out_of_order = 0;  // sequence not newer than the last accepted (duplicates too)
  std::uint64_t dropped = 0;       // sequence numbers skipped between accepted packets
  std::uint64_t foreign = 0;       // from another address than the robot's
  std::uint64_t restarts = 0;      // the robot started again (its sequence went back)
  std::uint64_t saturated_commands = 0;
  std::uint64_t non_finite_commands = 0;
  std::uint64_t damping_commands = 0;       // commands sent in damping mode
  std::uint64_t estop_commands = 0;         // commands sent in estop mode
  std::uint64_t last_sensor_sequence = 0;   // the robot's own numbering
  std::uint64_t last_answered_command = 0;  // command_sequence of the last accepted packet
  double last_robot_time = std::numeric_limits<double>::quiet_NaN();  // of that packet, s
  double last_round_trip_s = 0;  // command sent -> first packet answering it (0: none yet)
  double since_last_packet_s = 0;
  // Every fault so far, oldest first (shared: a copy of the status is cheap).
  std::shared_ptr<const std::vector<FaultRecord>> faults;
};

// What SafeStop did.
struct SafeStopReport {
  std::uint64_t damping_commands = 0;
  std::uint64_t estop_commands = 0;
  bool estop_acknowledged = false;  // a sensor packet answered an estop command
  std::string error;                // a send that failed ("" otherwise)
};

class MarloHardwareIo final : public LeafSystem {
 public:
  explicit MarloHardwareIo(const MarloHardwareIoConfig& config, std::string name = "hardware_io");
  ~MarloHardwareIo() override;

  const InputPort& motor_torque_input() const { return get_input_port(0); }
  const OutputPort& sensors_output() const { return get_output_port(0); }
  const OutputPort& hardware_status_output() const { return get_output_port(1); }
  // Optional (unconnected: run): the controller's or the operator's request.
  const InputPort& mode_request_input() const { return get_input_port(1); }
  const MarloHardwareIoConfig& config() const { return config_; }

  // The status, also when the last update failed part way (a lock-step
  // timeout throws after sending and receiving: its counters are here).
  HardwareStatus CurrentStatus(const Context& context) const;

  // The way out of a run, whatever ended it: damping commands (new
  // sequence numbers, one per period of wall clock, or sooner when the
  // robot answers in lock-step) for `damping_duration` seconds, then estop
  // commands until one is answered (at most `estop_attempts`, one period
  // apart). Packets that arrive are counted as usual. Closes every open
  // fault (on_fault_end) and records a fault "stop". Never throws.
  SafeStopReport SafeStop(Context* context, double damping_duration, const std::string& why,
                          int estop_attempts = 20) const;

  // The command the block sends for `torque` (saturation and the NaN guard;
  // the watchdog's damping is applied by the update). Exposed for tests.
  CommandPacket MakeCommand(const Eigen::VectorXd& torque, HardwareStatus* status) const;

 private:
  struct Link;
  struct Memory {
    MarloSensorMessage sensors;
    HardwareStatus status;
    std::uint64_t next_command = 1;
    std::int64_t last_packet_ns = 0;  // steady clock, of the last accepted plausible packet
    std::int64_t pending_send_ns = 0;
    std::uint64_t pending_command = 0;  // the last command whose answer is awaited
    bool newest_implausible = false;    // the newest in-order packet failed SensorLimits
    std::string implausible_reason;
    // The shift of the robot's sequence and time since its last restart.
    std::uint64_t sequence_offset = 0;
    double time_offset = 0;
    double restart_hold_until = -1;  // controller time; damping before it
    std::string restart_reason;
  };
  Link& GetLink(const Context& context) const;
  std::int64_t NowNs() const;
  // Decodes and checks one datagram; true when it was accepted.
  bool Accept(const Datagram& datagram, double now_s, Memory* memory) const;
  void Send(Link& link, const CommandPacket& command, Memory* memory) const;
  // Sets the command's mode for the faults now active and keeps the history.
  void ApplyFaults(const Context& context, double now_s, CommandPacket* command,
                   Memory* memory) const;
  void Track(double now_s, const std::string& kind, const std::string& detail, CommandMode mode,
             Memory* memory) const;
  void Connect(const Context& context, State* next) const;
  void Update(const Context& context, State* next) const;
  void UpdateOrThrow(const Context& context, Link& link, Memory* memory) const;

  MarloHardwareIoConfig config_;
  UdpAddress robot_, local_;
  int memory_index_ = 0;
  int link_index_ = 0;
};

}  // namespace marlo::systems
