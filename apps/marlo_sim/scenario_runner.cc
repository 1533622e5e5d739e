#include "apps/marlo_sim/scenario_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "apps/marlo_sim/fall_monitor.h"
#include "diagrams/walking_simulation.h"
#include "plants/simbody/marlo_plant.h"
#include "systems/analysis/simulator.h"
#include "systems/framework/atomic_file.h"
#include "systems/framework/graphviz.h"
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

}  // namespace

RunResult RunScenario(const Scenario& scenario, const RunOptions& options) {
  RunResult result;
  const double duration = options.duration.value_or(scenario.duration);
  if (!(duration > 0) || !std::isfinite(duration)) {
    throw std::invalid_argument("RunScenario: the duration must be a finite number > 0 s, found " +
                                std::to_string(duration));
  }
  const bool write = !options.out_dir.empty();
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
    failed.error = std::string("building the simulation: ") + e.what();
    write_summary(failed);
    throw;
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
  auto fall = std::make_shared<FallRecord>();
  const systems::Monitor fall_monitor = MakeFallMonitor(
      *simulation.diagram, *simulation.plant, scenario.terrain, options.summary.fall, fall);
  const std::atomic<bool>* interrupt = options.interrupt;
  simulator.set_monitor([fall_monitor, interrupt](const systems::Context& context) {
    if (interrupt != nullptr && interrupt->load()) {
      return systems::MonitorStatus::Stop("interrupted");
    }
    return fall_monitor(context);
  });

  RunInfo info;
  std::vector<double> tick_us;
  const auto wall_start = std::chrono::steady_clock::now();
  try {
    simulator.Initialize();
    systems::AdvanceResult advance;
    if (options.benchmark) {
      const double period = ToWalkingSimulationConfig(scenario).controller.period;
      tick_us.reserve(static_cast<std::size_t>(duration / period) + 1);
      for (long k = 1; !advance.stopped_by_monitor; ++k) {
        const double target = std::min(duration, static_cast<double>(k) * period);
        const auto tick_start = std::chrono::steady_clock::now();
        advance = simulator.AdvanceTo(target);
        tick_us.push_back(
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - tick_start)
                .count());
        if (target >= duration) break;
      }
    } else {
      advance = simulator.AdvanceTo(duration);
    }
    info.end_time = advance.time;
    info.stopped_by_monitor = advance.stopped_by_monitor;
    info.stop_reason = advance.stop_reason;
  } catch (const std::exception& e) {
    info.end_time = simulator.get_context().get_time();
    info.error = e.what();
  }
  info.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  // The simulator's own clock covers its steps only, not the set-up above.
  info.realtime_factor = simulator.statistics().realtime_factor();
  if (info.realtime_factor <= 0 && info.wall_time_s > 0) {
    info.realtime_factor = info.end_time / info.wall_time_s;
  }
  info.fall_detected = fall->fell;
  if (info.stopped_by_monitor && info.stop_reason == "interrupted") {
    info.error = "interrupted at t = " + std::to_string(info.end_time) + " s";
  }

  const systems::Context& log_context =
      simulation.diagram->GetSubsystemContext(*log_sink, simulator.get_context());
  RunSummary summary;
  try {
    summary = SummarizeRun(log_sink->GetLog(log_context), log_sink->column_names(),
                           scenario.speed_profile, info, options.summary);
  } catch (const std::exception& e) {
    summary.error = (info.error.empty() ? "" : info.error + "; ") +
                    std::string("summarizing the log: ") + e.what();
    summary.duration_s = info.end_time;
  }
  summary.scenario = scenario.name;
  if (!tick_us.empty()) {
    summary.tick_p50_us = Percentile(tick_us, 0.50);
    summary.tick_p99_us = Percentile(tick_us, 0.99);
  }
  if (write) {
    const fs::path csv = options.out_dir / "log.csv";
    log_sink->WriteCsv(log_context, csv);
    result.written.push_back(csv);
  }
  write_summary(summary);
  result.summary = std::move(summary);
  result.log = log_sink->GetLog(log_context);
  result.log_columns = log_sink->column_names();
  return result;
}

}  // namespace marlo::sim
