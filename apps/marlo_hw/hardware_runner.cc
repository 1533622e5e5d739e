#include "apps/marlo_hw/hardware_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "diagrams/hardware_log_vector.h"
#include "diagrams/walking_log_vector.h"
#include "systems/analysis/simulator.h"
#include "systems/controllers/gait_supervisor.h"
#include "systems/estimators/control_state.h"
#include "systems/framework/atomic_file.h"
#include "systems/framework/graphviz.h"

namespace marlo::hw {
namespace {

namespace fs = std::filesystem;

// The nearest-rank percentile of `samples` (sorted here).
double NearestRank(std::vector<double> samples, double p) {
  std::sort(samples.begin(), samples.end());
  const double rank = std::ceil(p * static_cast<double>(samples.size()));
  const std::size_t i = static_cast<std::size_t>(std::max(1.0, rank)) - 1;
  return samples[std::min(i, samples.size() - 1)];
}

std::string ModeName(systems::ControllerMode mode) {
  switch (mode) {
    case systems::ControllerMode::kWalk:
      return "walk";
    case systems::ControllerMode::kDamping:
      return "damping";
    case systems::ControllerMode::kZero:
      return "zero";
  }
  return "unknown";
}

int Column(const std::vector<std::string>& columns, const std::string& name) {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::logic_error("the walking log has no column " + name);
  return static_cast<int>(it - columns.begin());
}

// Round trips of connect requests (each answered with the present state,
// no plant step): the latency of the link and the robot's packet handling.
std::vector<double> PingRoundTrips(const std::string& robot, int count) {
  const systems::UdpAddress to = systems::UdpAddress::Parse(robot, "robot");
  systems::UdpSocket socket(systems::UdpAddress::Parse(to.is_ipv6 ? "[::]:0" : "0.0.0.0:0"));
  const std::vector<std::uint8_t> hello = systems::EncodeCommandPacket({});
  std::vector<double> us;
  for (int i = 0; i < count; ++i) {
    const auto start = std::chrono::steady_clock::now();
    socket.SendTo(hello, to);
    // A reply that does not decode, or none within a second, is no sample.
    auto reply = socket.Receive(std::chrono::seconds(1));
    if (!reply || !systems::DecodeSensorPacket(reply->bytes).ok()) continue;
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  return us;
}

// The walking log's columns, then the hardware log's (the same instants).
std::string LogCsv(const systems::VectorLog& walking, const systems::VectorLog& hardware) {
  std::string text = "time";
  for (const std::string& name : diagrams::WalkingLogColumns()) text += "," + name;
  for (const std::string& name : diagrams::HardwareLogColumns()) text += "," + name;
  text += "\n";
  char buffer[32];
  const std::size_t rows = std::min(walking.size(), hardware.size());
  for (std::size_t i = 0; i < rows; ++i) {
    std::snprintf(buffer, sizeof(buffer), "%.9g", walking.times[i]);
    text += buffer;
    for (const Eigen::VectorXd* values : {&walking.values[i], &hardware.values[i]}) {
      for (Eigen::Index j = 0; j < values->size(); ++j) {
        std::snprintf(buffer, sizeof(buffer), ",%.9g", (*values)[j]);
        text += buffer;
      }
    }
    text += "\n";
  }
  return text;
}

nlohmann::ordered_json FaultJson(const systems::FaultRecord& f) {
  return {{"kind", f.kind},
          {"start_s", f.start_s},
          {"duration_s", f.duration_s},
          {"commanded", std::string(systems::CommandModeName(f.commanded))},
          {"detail", f.detail}};
}

}  // namespace

std::string FaultToLine(const systems::FaultRecord& f) {
  char times[96];
  std::snprintf(times, sizeof(times), " at t = %.3f s for %.3f s", f.start_s, f.duration_s);
  return "fault " + f.kind + times + " (" + std::string(systems::CommandModeName(f.commanded)) +
         "): " + f.detail;
}

HardwareRunResult RunHardware(const HardwareRunOptions& options) {
  if (!(options.duration > 0) || !std::isfinite(options.duration)) {
    throw std::invalid_argument("RunHardware: duration must be a finite number > 0 s, got " +
                                std::to_string(options.duration));
  }
  const bool lockstep = options.config.hardware.clock == systems::HardwareClock::kLockStep;
  // The loop's timing: the wall time at each update (real time only).
  std::vector<std::chrono::steady_clock::time_point> update_times;
  diagrams::HardwareDiagramConfig config = options.config;
  if (!lockstep && !options.benchmark) {
    update_times.reserve(static_cast<std::size_t>(options.duration / config.controller.period) +
                         16);
    config.hardware.on_update = [&update_times, previous = config.hardware.on_update] {
      update_times.push_back(std::chrono::steady_clock::now());
      if (previous) previous();
    };
  }
  diagrams::HardwareDiagram hw = diagrams::MakeHardwareDiagram(config);
  HardwareRunResult result;
  HardwareRunSummary& summary = result.summary;
  summary.robot = options.config.hardware.robot;
  summary.clock = lockstep ? "lock-step" : "real time";
  const bool write = !options.out_dir.empty();
  if (write) {
    fs::create_directories(options.out_dir);
    const fs::path dot = options.out_dir / "diagram.dot";
    systems::WriteGraphviz(*hw.diagram, dot, {});
    result.written.push_back(dot);
  }

  systems::Simulator simulator(*hw.diagram);
  // Real time: the simulator's pacing is the controller's clock; lock-step:
  // the robot's answers are.
  simulator.set_target_realtime_rate(lockstep ? 0.0 : 1.0);
  const std::atomic<bool>* interrupt = options.interrupt;
  double next_status = 0;
  simulator.set_monitor([&](const systems::Context& root) {
    if (interrupt != nullptr && interrupt->load()) {
      return systems::MonitorStatus::Stop("interrupted");
    }
    if (options.on_status && root.get_time() >= next_status) {
      next_status = root.get_time() + options.status_period;
      const auto& supervisor =
          hw.diagram->GetOutputPort("supervisor_status").Eval<systems::SupervisorStatus>(root);
      const auto& state =
          hw.controller->GetOutputPort("control_state")
              .Eval<systems::ControlState>(hw.diagram->GetSubsystemContext(*hw.controller, root));
      options.on_status(
          hw.diagram->GetOutputPort("hardware_status").Eval<systems::HardwareStatus>(root),
          ModeName(supervisor.mode), state.previous_step_speed);
    }
    return systems::MonitorStatus::Continue();
  });
  const systems::OutputPort& status_port = hw.diagram->GetOutputPort("hardware_status");
  std::vector<double> tick_us, round_trip_us;
  const auto wall_start = std::chrono::steady_clock::now();
  try {
    simulator.Initialize();
    summary.started = true;
    if (options.benchmark) {
      const double period = options.config.controller.period;
      const long ticks = std::lround(options.duration / period);
      std::uint64_t answered = 0;
      for (long k = 1; k <= ticks; ++k) {
        const auto start = std::chrono::steady_clock::now();
        const auto advance = simulator.AdvanceTo(static_cast<double>(k) * period);
        tick_us.push_back(
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                .count());
        const auto& status = status_port.Eval<systems::HardwareStatus>(simulator.get_context());
        // One figure per answered command (in real time a tick may have none).
        if (status.last_answered_command != answered && status.last_round_trip_s > 0) {
          round_trip_us.push_back(1e6 * status.last_round_trip_s);
          answered = status.last_answered_command;
        }
        if (advance.stopped_by_monitor) {
          summary.error = advance.stop_reason;
          break;
        }
      }
    } else {
      const auto advance = simulator.AdvanceTo(options.duration);
      if (advance.stopped_by_monitor) summary.error = advance.stop_reason;
    }
  } catch (const std::exception& e) {
    summary.error = e.what();
  }
  const systems::Context& context = simulator.get_context();
  summary.duration_s = context.get_time();
  if (summary.error == "interrupted") {
    summary.error = "interrupted at t = " + std::to_string(summary.duration_s) + " s";
  }
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary.realtime_factor = summary.wall_time_s > 0 ? summary.duration_s / summary.wall_time_s : 0;
  systems::Context& hardware_context =
      hw.diagram->GetMutableSubsystemContext(*hw.hardware, &simulator.get_mutable_context());
  if (summary.started) {
    // Whatever ended the run, the robot's last commands are damping, then estop.
    summary.stop = hw.hardware->SafeStop(&hardware_context, options.stop_damping_s,
                                         summary.error.empty() ? "end of the run" : summary.error);
  }
  summary.hardware = hw.hardware->CurrentStatus(hardware_context);
  if (summary.hardware.faults) summary.faults = *summary.hardware.faults;
  if (options.benchmark && options.ping_count > 0 && summary.started) {
    const std::vector<double> ping =
        PingRoundTrips(options.config.hardware.robot, options.ping_count);
    if (!ping.empty()) {
      summary.ping_p50_us = NearestRank(ping, 0.50);
      summary.ping_p99_us = NearestRank(ping, 0.99);
    }
  }
  const auto& supervisor =
      hw.diagram->GetOutputPort("supervisor_status").Eval<systems::SupervisorStatus>(context);
  summary.supervisor_mode = ModeName(supervisor.mode);
  summary.supervisor_reason = supervisor.reason;

  const systems::Context& log_context = hw.diagram->GetSubsystemContext(*hw.log, context);
  result.log = hw.log->GetLog(log_context);
  const std::vector<std::string> columns = diagrams::WalkingLogColumns();
  const int step = Column(columns, "step"), v = Column(columns, "v_measured");
  const int tau = Column(columns, "tau_" + std::string(systems::kMotorNames[0]));
  for (const Eigen::VectorXd& row : result.log.values) {
    summary.steps = std::max(summary.steps, std::lround(row[step]));
    summary.mean_speed_last_step_mps = row[v];
    summary.max_motor_torque_nm = std::max(
        summary.max_motor_torque_nm, row.segment(tau, systems::kNumMotors).cwiseAbs().maxCoeff());
  }
  if (!tick_us.empty()) {
    summary.tick_p50_us = NearestRank(tick_us, 0.50);
    summary.tick_p99_us = NearestRank(tick_us, 0.99);
  }
  if (update_times.size() > 2) {
    const double period_us = 1e6 * options.config.controller.period;
    std::vector<double> jitter;
    long missed = 0;
    for (std::size_t k = 1; k < update_times.size(); ++k) {
      const double dt =
          std::chrono::duration<double, std::micro>(update_times[k] - update_times[k - 1]).count();
      jitter.push_back(std::abs(dt - period_us));
      missed += std::max(0L, std::lround(dt / period_us) - 1);
    }
    summary.period_jitter_p50_us = NearestRank(jitter, 0.50);
    summary.period_jitter_p99_us = NearestRank(jitter, 0.99);
    summary.period_jitter_p999_us = NearestRank(jitter, 0.999);
    summary.period_jitter_max_us = *std::max_element(jitter.begin(), jitter.end());
    summary.missed_periods = missed;
  }
  if (!round_trip_us.empty()) {
    summary.round_trip_p50_us = NearestRank(round_trip_us, 0.50);
    summary.round_trip_p99_us = NearestRank(round_trip_us, 0.99);
  }
  const systems::Context& hardware_log_context =
      hw.diagram->GetSubsystemContext(*hw.hardware_log, context);
  result.hardware_log = hw.hardware_log->GetLog(hardware_log_context);
  if (write) {
    const fs::path csv = options.out_dir / "log.csv";
    systems::WriteFileAtomically(csv, LogCsv(result.log, result.hardware_log));
    result.written.push_back(csv);
    const fs::path json = options.out_dir / "summary.json";
    systems::WriteFileAtomically(json, HardwareSummaryToJson(summary) + "\n");
    result.written.push_back(json);
  }
  return result;
}

std::string HardwareSummaryToJson(const HardwareRunSummary& s) {
  const systems::HardwareStatus& h = s.hardware;
  nlohmann::ordered_json j;
  j["robot"] = s.robot;
  j["clock"] = s.clock;
  j["duration_s"] = s.duration_s;
  j["wall_time_s"] = s.wall_time_s;
  j["realtime_factor"] = s.realtime_factor;
  j["steps"] = s.steps;
  j["v_measured_mps"] = std::isfinite(s.mean_speed_last_step_mps)
                            ? nlohmann::ordered_json(s.mean_speed_last_step_mps)
                            : nlohmann::ordered_json();
  j["max_motor_torque_nm"] = s.max_motor_torque_nm;
  j["supervisor_mode"] = s.supervisor_mode;
  j["supervisor_reason"] = s.supervisor_reason;
  j["started"] = s.started;
  j["hardware"] = {{"connected", h.connected},
                   {"stale", h.stale},
                   {"last_mode", std::string(systems::CommandModeName(h.last_mode))},
                   {"fault", h.fault},
                   {"last_error", h.last_error},
                   {"commands_sent", h.commands_sent},
                   {"datagrams_received", h.datagrams_received},
                   {"packets_accepted", h.packets_accepted},
                   {"malformed", h.malformed},
                   {"implausible", h.implausible},
                   {"out_of_order", h.out_of_order},
                   {"dropped", h.dropped},
                   {"foreign", h.foreign},
                   {"restarts", h.restarts},
                   {"saturated_commands", h.saturated_commands},
                   {"non_finite_commands", h.non_finite_commands},
                   {"damping_commands", h.damping_commands},
                   {"estop_commands", h.estop_commands},
                   {"last_sensor_sequence", h.last_sensor_sequence}};
  j["faults"] = nlohmann::ordered_json::array();
  for (const systems::FaultRecord& f : s.faults) j["faults"].push_back(FaultJson(f));
  j["stop"] = {{"damping_commands", s.stop.damping_commands},
               {"estop_commands", s.stop.estop_commands},
               {"estop_acknowledged", s.stop.estop_acknowledged},
               {"error", s.stop.error}};
  const auto optional = [&](const char* key, const std::optional<double>& value) {
    if (value) j[key] = *value;
  };
  optional("tick_p50_us", s.tick_p50_us);
  optional("tick_p99_us", s.tick_p99_us);
  optional("round_trip_p50_us", s.round_trip_p50_us);
  optional("round_trip_p99_us", s.round_trip_p99_us);
  optional("ping_p50_us", s.ping_p50_us);
  optional("ping_p99_us", s.ping_p99_us);
  optional("period_jitter_p50_us", s.period_jitter_p50_us);
  optional("period_jitter_p99_us", s.period_jitter_p99_us);
  optional("period_jitter_p999_us", s.period_jitter_p999_us);
  optional("period_jitter_max_us", s.period_jitter_max_us);
  if (s.missed_periods) j["missed_periods"] = *s.missed_periods;
  j["error"] = s.error;
  return j.dump(2);
}

std::string HardwareSummaryToLine(const HardwareRunSummary& s) {
  std::ostringstream line;
  line << "marlo-hw: " << s.clock << " with " << s.robot << ", t = " << s.duration_s << " s in "
       << s.wall_time_s << " s wall, steps " << s.steps << ", supervisor " << s.supervisor_mode
       << ", commands " << s.hardware.commands_sent << ", accepted " << s.hardware.packets_accepted
       << ", malformed " << s.hardware.malformed << ", out of order " << s.hardware.out_of_order
       << ", dropped " << s.hardware.dropped << ", implausible " << s.hardware.implausible
       << ", faults " << s.faults.size() << ", stop: damping " << s.stop.damping_commands
       << " estop " << s.stop.estop_commands
       << (s.stop.estop_acknowledged ? " (acknowledged)" : " (not acknowledged)");
  if (s.round_trip_p50_us) {
    line << ", round trip p50 " << *s.round_trip_p50_us << " us p99 " << *s.round_trip_p99_us
         << " us";
  }
  if (s.ping_p50_us)
    line << ", ping p50 " << *s.ping_p50_us << " us p99 " << *s.ping_p99_us << " us";
  if (s.period_jitter_p50_us) {
    line << ", period jitter p50 " << *s.period_jitter_p50_us << " us p99 "
         << *s.period_jitter_p99_us << " us p99.9 " << *s.period_jitter_p999_us << " us max "
         << *s.period_jitter_max_us << " us, missed periods " << *s.missed_periods;
  }
  if (!s.error.empty()) line << ", error: " << s.error;
  return line.str();
}

}  // namespace marlo::hw
