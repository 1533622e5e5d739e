#pragma once
// OperatorConsole: the operator of a robot run, from the keyboard of the
// terminal marlo-hw runs in (no display needed) and from a small UDP
// message, e.g. from a gamepad bridge. What it holds is read each control
// tick by the hardware diagram (HardwareDiagramConfig::operator_command and
// operator_request).
//
// Keys (one byte each, no Enter; the terminal is put in raw mode while the
// console reads it and restored after):
//   w walk   s stand (speed 0: MARLO steps in place, it cannot stand still)
//   + / -    speed up / down by 0.05 m/s   0 speed 0
//   [ / ]    heading 10 deg to the left / right (3D; 0 is the way the robot
//            faced at the controller's first sensor message)
//   d damping (the controller's safe mode; the robot damps its joints)
//   e or space  e-stop, latching: estop commands until the program ends
//   q quit (as Ctrl-C)
// UDP operator message (version 1): one ASCII datagram per command,
//   "MRLO-OP 1 <command>" with <command> one of: walk, stand, damping,
//   estop, speed <m/s>, heading <deg> (in [-3600, 3600]); anything else is
//   rejected and counted. The planar controller ignores the heading.
// Walk and stand leave damping; nothing leaves the e-stop.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "systems/hardware/marlo_hardware_io.h"
#include "systems/hardware/udp_socket.h"
#include "systems/messages/marlo_messages.h"

namespace marlo::hw {

struct OperatorState {
  double speed = 0;        // m/s, commanded when walking
  double heading_deg = 0;  // the target heading (OperatorCommand::target_heading)
  bool damping = false;    // the operator asked for damping
  bool estop = false;      // latched
  std::uint64_t keys = 0, messages = 0, rejected = 0;
  std::string last_rejected;  // the last rejected message and why
};

class OperatorConsole {
 public:
  inline static constexpr double kSpeedStep = 0.05;   // m/s per key
  inline static constexpr double kMaxSpeed = 2.0;     // m/s, |speed|
  inline static constexpr double kHeadingStep = 10;   // deg per key
  inline static constexpr double kMaxHeading = 3600;  // deg, |heading|

  // `initial_speed`: the speed before any key. `quit` is set by 'q'.
  OperatorConsole(double initial_speed, std::atomic<bool>* quit);
  ~OperatorConsole();
  OperatorConsole(const OperatorConsole&) = delete;
  OperatorConsole& operator=(const OperatorConsole&) = delete;

  // Reads keys from `fd` (a terminal: put in raw mode, restored on Stop) in
  // a thread of its own.
  void StartKeyboard(int fd);
  // Listens for operator messages on `bind` (HOST:PORT; port 0 picks one).
  void StartUdp(const std::string& bind);
  std::optional<systems::UdpAddress> udp_address() const;
  void Stop();

  // What each key and message does (also called by the threads).
  void HandleKey(char key);
  // "" when taken, else why it was rejected.
  std::string HandleMessage(const std::string& text);

  OperatorState state() const;
  systems::OperatorCommand Command() const;
  systems::CommandRequest Request() const;

 private:
  mutable std::mutex mutex_;
  OperatorState state_;
  std::atomic<bool>* quit_;
  std::atomic<bool> stop_{false};
  int keyboard_fd_ = -1;
  bool restore_terminal_ = false;
  struct TerminalMode;
  std::unique_ptr<TerminalMode> saved_mode_;
  std::unique_ptr<systems::UdpSocket> udp_;
  std::thread keyboard_thread_, udp_thread_;
};

// The live status line: mode, speed commanded and measured, faults, counters.
std::string OperatorStatusLine(const OperatorState& state, const std::string& supervisor_mode,
                               double v_measured, const systems::HardwareStatus& hardware);

}  // namespace marlo::hw
