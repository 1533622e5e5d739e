#include "apps/marlo_sim/scenario_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <sstream>
#include <stdexcept>

#include "apps/marlo_sim/fall_monitor.h"
#include "diagrams/walking_simulation.h"
#include "plants/simbody/marlo_plant.h"
#include "systems/analysis/simulator.h"
#include "systems/framework/atomic_file.h"
#include "systems/framework/graphviz.h"
#include "systems/primitives/csv_log_file.h"
#include "systems/primitives/vector_log_sink.h"

namespace marlo::sim {
namespace {

namespace fs = std::filesystem;

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0;
  const std::size_t index =
      std::min(values.size() - 1,
               static_cast<std::size_t>(std::floor(fraction * (values.size() - 1) + 0.5)));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(index), values.end());
  return values[index];
}

std::string SignalName(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "signal " + std::to_string(signal);
  }
}

}  // namespace

RunResult RunScenario(const Scenario& scenario, const RunOptions& options) {
  RunResult result;
  const double duration = options.duration.value_or(scenario.duration);
  if (!(duration > 0) || !(duration <= kMaxScenarioDuration)) {
    std::ostringstream message;
    message << "RunScenario: the duration must be in (0, " << kMaxScenarioDuration
            << "] s (the scenario limit), found " << duration;
    throw std::invalid_argument(message.str());
  }
  const bool write = !options.out_dir.empty();
  if (write) {
    // A previous run's results must not pass for this one's if it is killed.
    for (const char* name : {"summary.json", "log.csv"}) {
      std::error_code error;
      fs::remove(options.out_dir / name, error);
      if (error) {
        throw std::runtime_error("cannot remove the previous run's " +
                                 (options.out_dir / name).string() + ": " + error.message());
      }
    }
  }
  const auto write_summary = [&](const RunSummary& summary) {
    if (!write) return;
    const fs::path path = options.out_dir / "summary.json";
    systems::WriteFileAtomically(path, SummaryToJson(summary) + "\n");
    result.written.push_back(path);
  };

  diagrams::WalkingSimulation simulation;
  try {
    simulation = diagrams::MakeWalkingSimulation(ToWalkingSimulationConfig(scenario));
    if (!simulation.diagram || !simulation.plant || !simulation.log) {
      throw std::logic_error("MakeWalkingSimulation returned an incomplete simulation");
    }
  } catch (const std::exception& e) {
    RunSummary failed;
    failed.scenario = scenario.name;
    // A file the scenario refers to: the key that led there, before its own message.
    std::string key;
    const std::string what = e.what();
    const std::pair<const char*, const fs::path*> files[] = {
        {"policy", &scenario.policy},
        {"fallback_policy", &scenario.fallback_policy},
        {"urdf", &scenario.urdf}};
    for (const auto& [name, path] : files) {
      if (key.empty() && !path->empty() && what.find(path->string()) != std::string::npos) {
        key = std::string(name) + ": ";
      }
    }
    failed.error = "building the simulation: " + key + what;
    write_summary(failed);
    if (key.empty()) throw;
    throw std::runtime_error(
        (scenario.file.empty() ? std::string() : scenario.file.string() + ": ") + key + what);
  }
  const systems::VectorLogSink* log_sink = simulation.log;
  // The run starts from the gait's own post-impact state; initial_speed adds
  // to its forward velocity (a perturbed start).
  simulation.initial_pose.torso_linear_velocity.x() += scenario.initial_speed;

  if (write) {
    const fs::path dot = options.out_dir / "diagram.dot";
    const std::vector<std::string> formats =
        options.render_diagram_png ? std::vector<std::string>{"png"} : std::vector<std::string>{};
    systems::WriteGraphviz(*simulation.diagram, dot, formats);
    result.written.push_back(dot);
  }

  systems::Simulator simulator(*simulation.diagram, simulation.CreateInitialContext());
  simulator.set_target_realtime_rate(options.realtime_rate);
  simulator.set_interrupt_flag(options.interrupt);
  auto fall = std::make_shared<FallRecord>();
  const systems::Monitor fall_monitor = MakeFallMonitor(
      *simulation.diagram, *simulation.plant, scenario.terrain, options.summary.fall, fall);
  using Clock = std::chrono::steady_clock;
  auto next_report = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(options.progress_interval_s));
  simulator.set_monitor([&, fall_monitor](const systems::Context& context) {
    if (options.progress && Clock::now() >= next_report) {
      options.progress(context.get_time(), duration);
      next_report = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(options.progress_interval_s));
    }
    return fall_monitor(context);
  });

  // The samples go to the summary and to log.csv as they become final.
  const systems::Context& log_context =
      simulation.diagram->GetSubsystemContext(*log_sink, simulator.get_context());
  RunSummaryAccumulator accumulator(log_sink->column_names(), scenario.speed_profile,
                                    options.summary);
  std::string summary_error;
  std::unique_ptr<systems::CsvLogFile> csv;
  std::string log_error;
  if (write) {
    try {
      csv = std::make_unique<systems::CsvLogFile>(options.out_dir / "log.csv",
                                                  log_sink->column_names());
    } catch (const std::exception& e) {
      log_error = e.what();
    }
  }
  log_sink->StreamSamples(
      log_context,
      [&](double t, const Eigen::VectorXd& values) {
        if (csv) csv->Append(t, values);
        if (!summary_error.empty()) return;
        try {
          accumulator.Add(t, values);
        } catch (const std::exception& e) {
          summary_error = e.what();
        }
      },
      options.keep_log);

  RunInfo info;
  std::vector<double> tick_us;
  const auto wall_start = Clock::now();
  try {
    simulator.Initialize();
    systems::AdvanceResult advance;
    if (options.benchmark) {
      const double period = ToWalkingSimulationConfig(scenario).controller.period;
      // Bounded: the duration is at most kMaxScenarioDuration.
      tick_us.reserve(static_cast<std::size_t>(std::min(duration / period, 1e7)) + 1);
      for (long k = 1; !advance.stopped_by_monitor && !advance.interrupted; ++k) {
        const double target = std::min(duration, static_cast<double>(k) * period);
        const auto tick_start = Clock::now();
        advance = simulator.AdvanceTo(target);
        tick_us.push_back(
            std::chrono::duration<double, std::micro>(Clock::now() - tick_start).count());
        if (target >= duration) break;
      }
    } else {
      advance = simulator.AdvanceTo(duration);
    }
    info.end_time = advance.time;
    info.stopped_by_monitor = advance.stopped_by_monitor || advance.interrupted;
    info.stop_reason = advance.interrupted ? "interrupted" : advance.stop_reason;
  } catch (const std::exception& e) {
    info.end_time = simulator.get_context().get_time();
    info.error = e.what();
  }
  info.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  // The simulator's own clock covers its steps only, not the set-up above.
  info.realtime_factor = simulator.statistics().realtime_factor();
  if (info.realtime_factor <= 0 && info.wall_time_s > 0) {
    info.realtime_factor = info.end_time / info.wall_time_s;
  }
  info.fall_detected = fall->fell;
  if (info.stopped_by_monitor && info.stop_reason == "interrupted") {
    const int signal = options.interrupt_signal != nullptr ? options.interrupt_signal->load() : 0;
    info.error = "interrupted" + (signal != 0 ? " by " + SignalName(signal) : std::string()) +
                 " at t = " + std::to_string(info.end_time) + " s";
  }
  log_sink->FinishStream(log_context);

  if (csv) {
    try {
      csv->Commit();
      result.written.push_back(csv->path());
    } catch (const std::exception& e) {
      log_error = e.what();
    }
  }
  RunSummary summary = accumulator.Finish(info);
  if (!summary_error.empty()) {
    summary.error = (summary.error.empty() ? "" : summary.error + "; ") +
                    "summarizing the log: " + summary_error;
  }
  if (!log_error.empty()) {
    // The summary covers the whole run even when log.csv is lost.
    summary.error =
        (summary.error.empty() ? "" : summary.error + "; ") + "log.csv not written: " + log_error;
  }
  summary.scenario = scenario.name;
  if (!tick_us.empty()) {
    summary.tick_p50_us = Percentile(tick_us, 0.50);
    summary.tick_p99_us = Percentile(tick_us, 0.99);
  }
  write_summary(summary);
  result.summary = std::move(summary);
  result.log = log_sink->GetLog(log_context);
  result.log_columns = log_sink->column_names();
  return result;
}

}  // namespace marlo::sim
