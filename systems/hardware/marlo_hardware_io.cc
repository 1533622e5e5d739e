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

std::string Number(double x) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", x);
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
  // The memory of an update that threw part way (what it sent and received).
  std::shared_ptr<Memory> in_flight;
};

std::string CheckSensorPlausibility(const MarloSensorMessage& m, const SensorLimits& limits,
                                    double previous_time) {
  double norm2 = 0;
  for (double q : m.imu_orientation) norm2 += q * q;
  const double norm = std::sqrt(norm2);
  if (!(std::abs(norm - 1.0) <= limits.quaternion_norm_tolerance)) {
    return "imu_orientation has norm " + Number(norm) + ", outside 1 +- " +
           Number(limits.quaternion_norm_tolerance);
  }
  auto beyond = [](const char* field, int i, double value, double limit, const char* unit) {
    return std::string(field) + "[" + std::to_string(i) + "] is " + Number(value) + " " + unit +
           ", beyond +-" + Number(limit);
  };
  for (int i = 0; i < 3; ++i) {
    if (!(std::abs(m.imu_angular_velocity[i]) <= limits.max_angular_rate)) {
      return beyond("imu_angular_velocity", i, m.imu_angular_velocity[i], limits.max_angular_rate,
                    "rad/s");
    }
    if (!(std::abs(m.imu_linear_acceleration[i]) <= limits.max_linear_acceleration)) {
      return beyond("imu_linear_acceleration", i, m.imu_linear_acceleration[i],
                    limits.max_linear_acceleration, "m/s^2");
    }
  }
  for (int i = 0; i < kNumMotors; ++i) {
    if (!(std::abs(m.motor_velocity[i]) <= limits.max_motor_velocity)) {
      return beyond("motor_velocity", i, m.motor_velocity[i], limits.max_motor_velocity, "rad/s");
    }
    if (!(m.motor_position[i] >= limits.motor_position_min[i] &&
          m.motor_position[i] <= limits.motor_position_max[i])) {
      return "motor_position[" + std::to_string(i) + "] (" + std::string(kMotorNames[i]) + ") is " +
             Number(m.motor_position[i]) + " rad, outside [" +
             Number(limits.motor_position_min[i]) + ", " + Number(limits.motor_position_max[i]) +
             "]";
    }
  }
  for (int i = 0; i < 2; ++i) {
    if (!(m.leg_force[i] >= limits.min_leg_force && m.leg_force[i] <= limits.max_leg_force)) {
      return "leg_force[" + std::to_string(i) + "] is " + Number(m.leg_force[i]) + " N, outside [" +
             Number(limits.min_leg_force) + ", " + Number(limits.max_leg_force) + "]";
    }
  }
  if (std::isfinite(previous_time) && m.time < previous_time) {
    return "time went back from " + Number(previous_time) + " s to " + Number(m.time) + " s";
  }
  return "";
}

MarloHardwareIo::MarloHardwareIo(const MarloHardwareIoConfig& config, std::string name)
    : LeafSystem(std::move(name)), config_(config) {
  const std::string what = "MarloHardwareIo '" + get_name() + "': ";
  robot_ = UdpAddress::Parse(config.robot, what + "robot");
  local_ = UdpAddress::Parse(config.local, what + "local");
  // The default local address is IPv4's any; an IPv6 robot needs IPv6's.
  if (robot_.is_ipv6 && !local_.is_ipv6 && config.local == MarloHardwareIoConfig{}.local) {
    local_ = UdpAddress::Parse("[::]:0", what + "local");
  }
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
  if (!(config.restart_hold >= 0) || !std::isfinite(config.restart_hold)) {
    throw std::invalid_argument(what + "restart_hold must be a finite number >= 0, got " +
                                std::to_string(config.restart_hold));
  }
  if (robot_.port == 0) {
    throw std::invalid_argument(what + "robot: port 0 in '" + config.robot +
                                "' is not a port a robot can listen on (1-65535)");
  }
  if (config.retries < 0) {
    throw std::invalid_argument(what + "retries must be >= 0, got " +
                                std::to_string(config.retries));
  }
  if (!config.now) throw std::invalid_argument(what + "now (the wall clock) is empty");

  DeclareVectorInputPort("motor_torque", kNumMotors, {{kMotorNames.begin(), kMotorNames.end()}});
  DeclareAbstractInputPort<CommandRequest>("mode_request", /*optional=*/true);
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
      status->fault =
          "non-finite torque in port 'motor_torque' element " + std::string(kMotorNames[m]);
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

bool MarloHardwareIo::Accept(const Datagram& datagram, double now_s, Memory* memory) const {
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
  const MarloSensorMessage& message = decoded.packet.message;
  const std::uint64_t sequence = message.sequence;
  const bool numbered = status.packets_accepted + status.implausible > 0;
  double previous_time = status.last_robot_time;
  if (numbered && sequence <= status.last_sensor_sequence) {
    if (decoded.packet.command_sequence <= status.last_answered_command) {
      ++status.out_of_order;
      return false;
    }
    // The robot started again (the rule in the header): go on from here,
    // the controller's view shifted to continue the old one.
    ++status.restarts;
    memory->restart_reason =
        "sensor sequence went back from " + std::to_string(status.last_sensor_sequence) + " to " +
        std::to_string(sequence) + " (robot time " + Number(status.last_robot_time) + " s -> " +
        Number(message.time) + " s) in a packet answering command " +
        std::to_string(decoded.packet.command_sequence);
    memory->restart_hold_until = now_s + config_.restart_hold;
    memory->sequence_offset = status.last_sensor_sequence + memory->sequence_offset + 1 - sequence;
    if (std::isfinite(status.last_robot_time)) {
      memory->time_offset =
          status.last_robot_time + memory->time_offset + config_.period - message.time;
    }
    previous_time = std::numeric_limits<double>::quiet_NaN();
  } else if (numbered) {
    status.dropped += sequence - status.last_sensor_sequence - 1;
  }
  status.last_sensor_sequence = sequence;
  status.last_answered_command = decoded.packet.command_sequence;
  const std::int64_t now = NowNs();
  if (memory->pending_command != 0 && decoded.packet.command_sequence >= memory->pending_command) {
    status.last_round_trip_s = 1e-9 * static_cast<double>(now - memory->pending_send_ns);
    memory->pending_command = 0;
  }
  const std::string implausible = CheckSensorPlausibility(message, config_.limits, previous_time);
  if (!implausible.empty()) {
    ++status.implausible;
    memory->newest_implausible = true;
    memory->implausible_reason = "sensor packet " + std::to_string(sequence) + ": " + implausible;
    status.last_error = "implausible " + memory->implausible_reason;
    // After a restart the old robot's time is no reference for the new one's.
    if (!std::isfinite(previous_time)) status.last_robot_time = previous_time;
    return false;
  }
  memory->newest_implausible = false;
  memory->sensors = message;
  memory->sensors.sequence = sequence + memory->sequence_offset;
  memory->sensors.time = message.time + memory->time_offset;
  memory->last_packet_ns = now;
  status.connected = true;
  ++status.packets_accepted;
  status.last_robot_time = message.time;
  return true;
}

void MarloHardwareIo::Send(Link& link, const CommandPacket& command, Memory* memory) const {
  link.socket->SendTo(EncodeCommandPacket(command), robot_);
  ++memory->status.commands_sent;
  memory->status.last_mode = command.mode;
  if (command.sequence != 0 && command.mode == CommandMode::kDamping) {
    ++memory->status.damping_commands;
  }
  if (command.mode == CommandMode::kEstop) ++memory->status.estop_commands;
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
      Accept(*d, context.get_time(), &memory);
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

void MarloHardwareIo::Track(double now_s, const std::string& kind, const std::string& detail,
                            CommandMode mode, Memory* memory) const {
  HardwareStatus& status = memory->status;
  const std::vector<FaultRecord>* history = status.faults.get();
  const FaultRecord* open =
      history && !history->empty() && history->back().open ? &history->back() : nullptr;
  if (open && open->kind == kind && open->commanded == mode) return;
  if (!open && kind.empty()) return;
  // Copy on write: a status copy shares the history until it changes.
  auto next = history ? std::make_shared<std::vector<FaultRecord>>(*history)
                      : std::make_shared<std::vector<FaultRecord>>();
  if (open) {
    FaultRecord& closed = next->back();
    closed.open = false;
    closed.duration_s = now_s - closed.start_s;
    if (config_.on_fault_end) config_.on_fault_end(closed);
  }
  // A fault that flaps every period must not grow the history without end.
  constexpr std::size_t kMaxFaults = 10000;
  if (!kind.empty() && next->size() < kMaxFaults) {
    next->push_back({kind, detail, now_s, 0.0, mode, true});
  }
  status.faults = std::move(next);
}

void MarloHardwareIo::ApplyFaults(const Context& context, double now_s, CommandPacket* command,
                                  Memory* memory) const {
  HardwareStatus& status = memory->status;
  CommandRequest request;
  if (mode_request_input().HasValue(context)) {
    request = mode_request_input().Eval<CommandRequest>(context);
  }
  std::string kind, detail;
  CommandMode mode = CommandMode::kDamping;
  if (request.mode == CommandMode::kEstop) {
    kind = request.kind.empty() ? "operator_estop" : request.kind;
    detail = request.reason;
    mode = CommandMode::kEstop;
  } else if (memory->newest_implausible) {
    kind = "implausible";
    detail = memory->implausible_reason;
  } else if (status.stale) {
    kind = "watchdog";
    detail = "no valid sensor packet from " + robot_.ToString() + " for " +
             Seconds(status.since_last_packet_s);
  } else if (now_s < memory->restart_hold_until) {
    kind = "robot_restart";
    detail = memory->restart_reason;
  } else if (command->mode == CommandMode::kDamping) {
    kind = "non_finite_torque";
    detail = status.fault;
  } else if (request.mode == CommandMode::kDamping) {
    kind = request.kind.empty() ? "controller_safe_mode" : request.kind;
    detail = request.reason;
  }
  if (kind.empty()) {
    status.fault.clear();
  } else {
    command->motor_torque.fill(0.0);
    command->mode = mode;
    status.fault = kind + ": " + detail + ": " + std::string(CommandModeName(mode));
  }
  Track(now_s, kind, detail, mode, memory);
}

void MarloHardwareIo::Update(const Context& context, State* next) const {
  if (config_.on_update) config_.on_update();
  Link& link = GetLink(context);
  Memory memory = context.get_abstract_state<Memory>(memory_index_);
  try {
    UpdateOrThrow(context, link, &memory);
  } catch (...) {
    link.in_flight = std::make_shared<Memory>(std::move(memory));
    throw;
  }
  link.in_flight.reset();
  next->get_mutable_abstract_state<Memory>(memory_index_) = std::move(memory);
}

void MarloHardwareIo::UpdateOrThrow(const Context& context, Link& link, Memory* memory_ptr) const {
  Memory& memory = *memory_ptr;
  HardwareStatus& status = memory.status;
  const double now_s = context.get_time();
  CommandPacket command = MakeCommand(motor_torque_input().Eval(context), &status);
  command.sequence = memory.next_command++;

  if (config_.clock == HardwareClock::kRealTime) {
    while (auto d = link.socket->Receive(std::chrono::microseconds(0))) Accept(*d, now_s, &memory);
    status.since_last_packet_s = 1e-9 * static_cast<double>(NowNs() - memory.last_packet_ns);
    status.stale = status.since_last_packet_s > config_.watchdog_timeout;
    ApplyFaults(context, now_s, &command, &memory);
    command.sensor_sequence = status.last_sensor_sequence;
    Send(link, command, &memory);
  } else {
    ApplyFaults(context, now_s, &command, &memory);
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
        Accept(*d, now_s, &memory);
      }
      if (status.last_answered_command >= command.sequence) break;
    }
    if (status.last_answered_command < command.sequence) {
      const std::string error =
          "MarloHardwareIo '" + get_name() + "' (lock-step): no sensor packet from " +
          robot_.ToString() + " answering command " + std::to_string(command.sequence) +
          " at t = " + std::to_string(now_s) + " s after " + std::to_string(config_.retries + 1) +
          " attempts of " + Seconds(config_.reply_timeout) +
          (status.last_error.empty() ? "" : "; last error: " + status.last_error);
      Track(now_s, "lockstep_timeout", error, command.mode, &memory);
      throw std::runtime_error(error);
    }
    status.since_last_packet_s = 1e-9 * static_cast<double>(NowNs() - memory.last_packet_ns);
    status.stale = false;
  }
}

HardwareStatus MarloHardwareIo::CurrentStatus(const Context& context) const {
  const Link& link = GetLink(context);
  if (link.in_flight) return link.in_flight->status;
  return context.get_abstract_state<Memory>(memory_index_).status;
}

SafeStopReport MarloHardwareIo::SafeStop(Context* context, double damping_duration,
                                         const std::string& why, int estop_attempts) const {
  SafeStopReport report;
  Link& link = GetLink(*context);
  Memory memory =
      link.in_flight ? *link.in_flight : context->get_abstract_state<Memory>(memory_index_);
  link.in_flight.reset();
  const double start_s = context->get_time();
  const auto wall_start = config_.now();
  const auto elapsed_s = [&] {
    return std::chrono::duration<double>(config_.now() - wall_start).count();
  };
  Track(start_s, "stop", why, CommandMode::kDamping, &memory);
  const auto period = Micros(config_.period);
  // Sends one command and takes what arrives until the next period's
  // deadline (absolute, so a late wake-up does not add up), but for half a
  // period at least, so a late command still hears its answer (lock-step:
  // until the answer, at most that); true when it was answered.
  auto deadline = config_.now();
  const auto exchange = [&](CommandMode mode) {
    CommandPacket command;
    command.sequence = memory.next_command++;
    command.sensor_sequence = memory.status.last_sensor_sequence;
    command.mode = mode;
    Send(link, command, &memory);
    deadline += period;
    const auto end = std::max(deadline, config_.now() + period / 2);
    const bool lockstep = config_.clock == HardwareClock::kLockStep;
    while (config_.now() < end) {
      if (lockstep && memory.status.last_answered_command >= command.sequence) break;
      auto d = link.socket->Receive(Until(end, config_.now()));
      if (!d) break;
      Accept(*d, start_s + elapsed_s(), &memory);
    }
    return memory.status.last_answered_command >= command.sequence;
  };
  try {
    const long damping = std::lround(std::max(0.0, damping_duration) / config_.period);
    for (long k = 0; k < damping; ++k) {
      exchange(CommandMode::kDamping);
      ++report.damping_commands;
    }
    // Any packet answering one of the estop commands acknowledges the estop
    // (in real time the robot answers at its next tick, maybe after the next
    // attempt went out).
    const std::uint64_t first_estop = memory.next_command;
    for (int k = 0; k < std::max(1, estop_attempts) && !report.estop_acknowledged; ++k) {
      exchange(CommandMode::kEstop);
      ++report.estop_commands;
      report.estop_acknowledged = memory.status.last_answered_command >= first_estop;
    }
  } catch (const std::exception& e) {
    report.error = e.what();
  }
  Track(start_s + elapsed_s(), "", "", CommandMode::kDamping, &memory);
  memory.status.last_mode =
      report.estop_commands > 0 ? CommandMode::kEstop : memory.status.last_mode;
  context->get_mutable_abstract_state<Memory>(memory_index_) = std::move(memory);
  return report;
}

}  // namespace marlo::systems
