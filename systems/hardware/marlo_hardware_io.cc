#include "systems/hardware/marlo_hardware_io.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace marlo::systems {
namespace {

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g s", s);
  return text;
}

std::chrono::microseconds Micros(double seconds) {
  return std::chrono::microseconds(static_cast<std::int64_t>(std::ceil(seconds * 1e6)));
}

std::chrono::microseconds Until(std::chrono::steady_clock::time_point end,
                                std::chrono::steady_clock::time_point now) {
  return std::max(std::chrono::microseconds(0),
                  std::chrono::ceil<std::chrono::microseconds>(end - now));
}

}  // namespace

// Per-context socket. A copied context must not share the socket (two runs
// would read each other's packets), so a copy starts closed and opens its own.
struct MarloHardwareIo::Link {
  Link() = default;
  Link(const Link&) {}
  Link& operator=(const Link&) {
    socket.reset();
    return *this;
  }
  std::shared_ptr<UdpSocket> socket;
};

MarloHardwareIo::MarloHardwareIo(const MarloHardwareIoConfig& config, std::string name)
    : LeafSystem(std::move(name)), config_(config) {
  const std::string what = "MarloHardwareIo '" + get_name() + "': ";
  robot_ = UdpAddress::Parse(config.robot, what + "robot");
  local_ = UdpAddress::Parse(config.local, what + "local");
  auto positive = [&](double value, const char* field) {
    if (!(value > 0) || !std::isfinite(value)) {
      throw std::invalid_argument(what + field + " must be a finite number > 0, got " +
                                  std::to_string(value));
    }
  };
  positive(config.period, "period");
  positive(config.watchdog_timeout, "watchdog_timeout");
  positive(config.reply_timeout, "reply_timeout");
  positive(config.connect_timeout, "connect_timeout");
  positive(config.leg_torque_limit, "leg_torque_limit");
  positive(config.hip_torque_limit, "hip_torque_limit");
  if (config.retries < 0) {
    throw std::invalid_argument(what + "retries must be >= 0, got " +
                                std::to_string(config.retries));
  }
  if (!config.now) throw std::invalid_argument(what + "now (the wall clock) is empty");

  DeclareVectorInputPort("motor_torque", kNumMotors, {{kMotorNames.begin(), kMotorNames.end()}});
  DeclareAbstractOutputPort<MarloSensorMessage>(
      "sensors", MarloSensorMessage{},
      [this](const Context& c, MarloSensorMessage* out) {
        *out = c.get_abstract_state<Memory>(memory_index_).sensors;
      },
      DirectFeedthrough::None());
  DeclareAbstractOutputPort<HardwareStatus>(
      "hardware_status", HardwareStatus{},
      [this](const Context& c, HardwareStatus* out) {
        *out = c.get_abstract_state<Memory>(memory_index_).status;
      },
      DirectFeedthrough::None());
  memory_index_ = DeclareAbstractState(Memory{});
  link_index_ = DeclareScratch(Link{});
  DeclareInitializationUnrestrictedUpdateEvent(Bind(&MarloHardwareIo::Connect));
  DeclarePeriodicUnrestrictedUpdateEvent(config.period, config.period,
                                         Bind(&MarloHardwareIo::Update));
}

MarloHardwareIo::~MarloHardwareIo() = default;

MarloHardwareIo::Link& MarloHardwareIo::GetLink(const Context& context) const {
  Link& link = context.get_scratch<Link>(link_index_);
  if (!link.socket) link.socket = std::make_shared<UdpSocket>(local_);
  return link;
}

std::int64_t MarloHardwareIo::NowNs() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(config_.now().time_since_epoch())
      .count();
}

CommandPacket MarloHardwareIo::MakeCommand(const Eigen::VectorXd& torque,
                                           HardwareStatus* status) const {
  CommandPacket command;
  command.mode = CommandMode::kRun;
  for (int m = 0; m < kNumMotors; ++m) {
    if (!std::isfinite(torque[m])) {
      // One bad element makes the whole command suspect: send none of it.
      command.motor_torque.fill(0.0);
      command.mode = CommandMode::kDamping;
      status->fault = "non-finite torque in port 'motor_torque' element " +
                      std::string(kMotorNames[m]) + ": damping";
      ++status->non_finite_commands;
      return command;
    }
  }
  bool saturated = false;
  for (int m = 0; m < kNumMotors; ++m) {
    const bool hip = m == kRightHip || m == kLeftHip;
    const double limit = hip ? config_.hip_torque_limit : config_.leg_torque_limit;
    command.motor_torque[m] = std::clamp(torque[m], -limit, limit);
    saturated = saturated || command.motor_torque[m] != torque[m];
  }
  if (saturated) ++status->saturated_commands;
  status->fault.clear();
  return command;
}

bool MarloHardwareIo::Accept(const Datagram& datagram, Memory* memory) const {
  HardwareStatus& status = memory->status;
  ++status.datagrams_received;
  if (datagram.from != robot_) {
    ++status.foreign;
    return false;
  }
  Decoded<SensorPacket> decoded = DecodeSensorPacket(datagram.bytes);
  if (!decoded.ok()) {
    ++status.malformed;
    status.last_error = decoded.error;
    return false;
  }
  const std::uint64_t sequence = decoded.packet.message.sequence;
  if (status.connected && sequence <= status.last_sensor_sequence) {
    ++status.out_of_order;
    return false;
  }
  if (status.connected) status.dropped += sequence - status.last_sensor_sequence - 1;
  const std::int64_t now = NowNs();
  memory->sensors = decoded.packet.message;
  memory->last_packet_ns = now;
  status.connected = true;
  ++status.packets_accepted;
  status.last_sensor_sequence = sequence;
  status.last_answered_command = decoded.packet.command_sequence;
  if (memory->pending_command != 0 && decoded.packet.command_sequence >= memory->pending_command) {
    status.last_round_trip_s = 1e-9 * static_cast<double>(now - memory->pending_send_ns);
    memory->pending_command = 0;
  }
  return true;
}

void MarloHardwareIo::Send(Link& link, const CommandPacket& command, Memory* memory) const {
  link.socket->SendTo(EncodeCommandPacket(command), robot_);
  ++memory->status.commands_sent;
  memory->status.last_mode = command.mode;
  if (command.sequence != 0 && memory->pending_command == 0) {
    memory->pending_command = command.sequence;
    memory->pending_send_ns = NowNs();
  }
}

// The connect request (command 0: no torque, damping) until the robot's
// first sensor packet arrives.
void MarloHardwareIo::Connect(const Context& context, State* next) const {
  Link& link = GetLink(context);
  Memory memory = context.get_abstract_state<Memory>(memory_index_);
  CommandPacket hello;  // sequence 0, damping, zero torques
  // Re-sent every 100 ms (a datagram may be lost, or the robot start late);
  // attempts are counted rather than timed so a frozen test clock ends too.
  const double interval = std::min(0.1, config_.connect_timeout);
  const auto resend = Micros(interval);
  const int attempts = static_cast<int>(std::ceil(config_.connect_timeout / interval - 1e-9));
  for (int attempt = 1; !memory.status.connected; ++attempt) {
    Send(link, hello, &memory);
    const auto attempt_end = config_.now() + resend;
    // A receive that times out ends the attempt (also under a test's frozen clock).
    while (!memory.status.connected && config_.now() < attempt_end) {
      auto d = link.socket->Receive(Until(attempt_end, config_.now()));
      if (!d) break;
      Accept(*d, &memory);
    }
    if (!memory.status.connected && attempt >= attempts) {
      throw std::runtime_error(
          "MarloHardwareIo '" + get_name() + "': no valid sensor packet from " + robot_.ToString() +
          " within " + Seconds(config_.connect_timeout) +
          " of the connect request (is the robot or marlo-robot-emulator running there?)" +
          (memory.status.last_error.empty() ? "" : "; last error: " + memory.status.last_error));
    }
  }
  memory.status.since_last_packet_s = 0;
  next->get_mutable_abstract_state<Memory>(memory_index_) = std::move(memory);
}

void MarloHardwareIo::Update(const Context& context, State* next) const {
  Link& link = GetLink(context);
  Memory memory = context.get_abstract_state<Memory>(memory_index_);
  HardwareStatus& status = memory.status;
  CommandPacket command = MakeCommand(motor_torque_input().Eval(context), &status);
  command.sequence = memory.next_command++;

  if (config_.clock == HardwareClock::kRealTime) {
    while (auto d = link.socket->Receive(std::chrono::microseconds(0))) Accept(*d, &memory);
    status.since_last_packet_s = 1e-9 * static_cast<double>(NowNs() - memory.last_packet_ns);
    status.stale = status.since_last_packet_s > config_.watchdog_timeout;
    if (status.stale) {
      command.motor_torque.fill(0.0);
      command.mode = CommandMode::kDamping;
      status.fault = "watchdog: no valid sensor packet from " + robot_.ToString() + " for " +
                     Seconds(status.since_last_packet_s) + ": damping";
    }
    command.sensor_sequence = status.last_sensor_sequence;
    Send(link, command, &memory);
  } else {
    command.sensor_sequence = status.last_sensor_sequence;
    const auto wait = Micros(config_.reply_timeout);
    for (int attempt = 0; attempt <= config_.retries; ++attempt) {
      // A re-send carries the same sequence: the robot answers it again
      // without advancing a second period.
      Send(link, command, &memory);
      const auto attempt_end = config_.now() + wait;
      while (status.last_answered_command < command.sequence && config_.now() < attempt_end) {
        auto d = link.socket->Receive(Until(attempt_end, config_.now()));
        if (!d) break;
        Accept(*d, &memory);
      }
      if (status.last_answered_command >= command.sequence) break;
    }
    if (status.last_answered_command < command.sequence) {
      throw std::runtime_error(
          "MarloHardwareIo '" + get_name() + "' (lock-step): no sensor packet from " +
          robot_.ToString() + " answering command " + std::to_string(command.sequence) +
          " at t = " + std::to_string(context.get_time()) + " s after " +
          std::to_string(config_.retries + 1) + " attempts of " + Seconds(config_.reply_timeout) +
          (status.last_error.empty() ? "" : "; last error: " + status.last_error));
    }
    status.since_last_packet_s = 1e-9 * static_cast<double>(NowNs() - memory.last_packet_ns);
    status.stale = false;
  }
  next->get_mutable_abstract_state<Memory>(memory_index_) = std::move(memory);
}

}  // namespace marlo::systems
