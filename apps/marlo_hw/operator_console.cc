#include "apps/marlo_hw/operator_console.h"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace marlo::hw {

struct OperatorConsole::TerminalMode {
  termios mode{};
};

OperatorConsole::OperatorConsole(double initial_speed, std::atomic<bool>* quit) : quit_(quit) {
  state_.speed = std::clamp(initial_speed, -kMaxSpeed, kMaxSpeed);
}

OperatorConsole::~OperatorConsole() { Stop(); }

void OperatorConsole::StartKeyboard(int fd) {
  keyboard_fd_ = fd;
  saved_mode_ = std::make_unique<TerminalMode>();
  if (isatty(fd) && tcgetattr(fd, &saved_mode_->mode) == 0) {
    // Raw enough for single keys: no line buffering, no echo; Ctrl-C still
    // raises SIGINT.
    termios raw = saved_mode_->mode;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
    raw.c_cc[VMIN] = 1;
    raw.c_cc[VTIME] = 0;
    restore_terminal_ = tcsetattr(fd, TCSANOW, &raw) == 0;
  }
  keyboard_thread_ = std::thread([this] {
    while (!stop_.load()) {
      pollfd p{keyboard_fd_, POLLIN, 0};
      const int ready = ::poll(&p, 1, 50);
      if (ready <= 0) continue;
      char key = 0;
      const ssize_t got = ::read(keyboard_fd_, &key, 1);
      if (got <= 0) break;  // end of input: the keyboard is gone, the rest goes on
      HandleKey(key);
    }
  });
}

void OperatorConsole::StartUdp(const std::string& bind) {
  udp_ = std::make_unique<systems::UdpSocket>(systems::UdpAddress::Parse(bind, "--operator-udp"));
  udp_thread_ = std::thread([this] {
    while (!stop_.load()) {
      auto datagram = udp_->Receive(std::chrono::milliseconds(50));
      if (!datagram) continue;
      HandleMessage(std::string(datagram->bytes.begin(), datagram->bytes.end()));
    }
  });
}

std::optional<systems::UdpAddress> OperatorConsole::udp_address() const {
  if (!udp_) return std::nullopt;
  return udp_->local_address();
}

void OperatorConsole::Stop() {
  stop_ = true;
  if (keyboard_thread_.joinable()) keyboard_thread_.join();
  if (udp_thread_.joinable()) udp_thread_.join();
  if (restore_terminal_) {
    tcsetattr(keyboard_fd_, TCSANOW, &saved_mode_->mode);
    restore_terminal_ = false;
  }
}

void OperatorConsole::HandleKey(char key) {
  std::lock_guard lock(mutex_);
  ++state_.keys;
  switch (key) {
    case 'w':
      state_.damping = false;
      break;
    case 's':
      state_.damping = false;
      state_.speed = 0;
      break;
    case '+':
    case '=':
      state_.speed = std::min(kMaxSpeed, state_.speed + kSpeedStep);
      break;
    case '-':
      state_.speed = std::max(-kMaxSpeed, state_.speed - kSpeedStep);
      break;
    case '0':
      state_.speed = 0;
      break;
    case '[':
      state_.heading_deg = std::min(kMaxHeading, state_.heading_deg + kHeadingStep);
      break;
    case ']':
      state_.heading_deg = std::max(-kMaxHeading, state_.heading_deg - kHeadingStep);
      break;
    case 'd':
      state_.damping = true;
      break;
    case 'e':
    case ' ':
      state_.estop = true;
      break;
    case 'q':
      if (quit_) quit_->store(true);
      break;
    default:
      break;
  }
  // Speeds are kept on the 0.05 grid so repeated keys do not drift.
  state_.speed = std::round(state_.speed / kSpeedStep) * kSpeedStep;
}

std::string OperatorConsole::HandleMessage(const std::string& text) {
  std::istringstream in(text);
  std::string magic, version, command, rest;
  in >> magic >> version >> command;
  double speed = 0, heading = 0;
  std::string error;
  // The command's number, within +-limit; else `error` says so.
  const auto read_number = [&](double limit, const char* range, double* number) {
    std::string value;
    in >> value;
    std::size_t used = 0;
    try {
      *number = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != value.size() || !(std::abs(*number) <= limit)) {
      error = command + ": expected a number in " + range + ", found \"" + value + "\"";
    }
  };
  if (magic != "MRLO-OP" || version != "1") {
    error = "expected \"MRLO-OP 1 <command>\"";
  } else if (command == "speed") {
    read_number(kMaxSpeed, "[-2, 2] m/s", &speed);
  } else if (command == "heading") {
    read_number(kMaxHeading, "[-3600, 3600] deg", &heading);
  } else if (command != "walk" && command != "stand" && command != "damping" &&
             command != "estop") {
    error = "unknown command \"" + command +
            "\" (walk, stand, damping, estop, speed <m/s>, heading <deg>)";
  }
  if (error.empty() && (in >> rest)) error = "unexpected \"" + rest + "\" after the command";
  std::lock_guard lock(mutex_);
  if (!error.empty()) {
    ++state_.rejected;
    state_.last_rejected = "\"" + text.substr(0, 64) + "\": " + error;
    return error;
  }
  ++state_.messages;
  if (command == "walk") state_.damping = false;
  if (command == "stand") {
    state_.damping = false;
    state_.speed = 0;
  }
  if (command == "damping") state_.damping = true;
  if (command == "estop") state_.estop = true;
  if (command == "speed") state_.speed = speed;
  if (command == "heading") state_.heading_deg = heading;
  return "";
}

OperatorState OperatorConsole::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

systems::OperatorCommand OperatorConsole::Command() const {
  std::lock_guard lock(mutex_);
  systems::OperatorCommand command;
  command.target_speed = state_.speed;
  command.target_heading = state_.heading_deg * M_PI / 180;
  command.stop = state_.damping || state_.estop;
  return command;
}

systems::CommandRequest OperatorConsole::Request() const {
  std::lock_guard lock(mutex_);
  systems::CommandRequest request;
  if (state_.estop) {
    request = {systems::CommandMode::kEstop, "operator_estop", "the operator's e-stop"};
  } else if (state_.damping) {
    request = {systems::CommandMode::kDamping, "operator_damping",
               "the operator asked for damping"};
  }
  return request;
}

std::string OperatorStatusLine(const OperatorState& state, const std::string& supervisor_mode,
                               double v_measured, const systems::HardwareStatus& hardware) {
  const auto* faults = hardware.faults.get();
  const bool open = faults && !faults->empty() && faults->back().open;
  char line[320];
  std::snprintf(line, sizeof(line),
                "%s%s | v_cmd %+.2f v_meas %+.2f m/s | heading %+.0f deg | %s | faults %zu%s%s | "
                "sent %llu acc %llu drop %llu ooo %llu bad %llu",
                state.estop ? "E-STOP " : "", supervisor_mode.c_str(), state.speed,
                std::isfinite(v_measured) ? v_measured : 0.0, state.heading_deg,
                std::string(systems::CommandModeName(hardware.last_mode)).c_str(),
                faults ? faults->size() : 0, open ? " open: " : "",
                open ? faults->back().kind.c_str() : "",
                static_cast<unsigned long long>(hardware.commands_sent),
                static_cast<unsigned long long>(hardware.packets_accepted),
                static_cast<unsigned long long>(hardware.dropped),
                static_cast<unsigned long long>(hardware.out_of_order),
                static_cast<unsigned long long>(hardware.malformed + hardware.implausible));
  return line;
}

}  // namespace marlo::hw
