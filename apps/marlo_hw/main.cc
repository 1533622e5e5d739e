// marlo-hw: the walking controller against the robot (or
// marlo-robot-emulator) through the hardware I/O block; writes DIR/log.csv,
// DIR/diagram.dot and DIR/summary.json (docs/hardware.md).
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>

#include "apps/marlo_hw/hardware_runner.h"
#include "apps/marlo_sim/scenario.h"

namespace {

std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);
extern "C" void OnInterrupt(int) { g_interrupted.store(true); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs the MARLO walking controller against the robot over UDP"};
  std::string robot = "127.0.0.1:7700", out_dir, policy, fallback_policy;
  std::string scenario_file =
      (marlo::sim::DefaultModelsDir() / "scenarios" / "planar_walk_0.8.yaml").string();
  std::optional<double> speed;
  double duration = 10, watchdog_ms = 20;
  bool lockstep = false, benchmark = false;
  app.add_option("--robot", robot, "HOST:PORT of the robot or marlo-robot-emulator")
      ->capture_default_str();
  app.add_option("--scenario", scenario_file,
                 "controller settings, policy and speed profile from this scenario")
      ->capture_default_str();
  app.add_option("--policy", policy, "gait library or learned policy (overrides the scenario's)");
  app.add_option("--fallback-policy", fallback_policy,
                 "policy for steps outside --policy's trained range (overrides the scenario's)");
  app.add_option("--speed", speed, "constant commanded speed, m/s (overrides the scenario's)")
      ->check(CLI::Range(-marlo::sim::kMaxScenarioSpeed, marlo::sim::kMaxScenarioSpeed));
  app.add_option("--duration", duration, "seconds of robot time")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--out", out_dir, "output folder (created if missing)")->required();
  app.add_flag("--lockstep", lockstep,
               "one robot period per command, waiting for each answer (default: real time)");
  app.add_option("--watchdog-ms", watchdog_ms, "stale sensor data after this many ms: damping")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--benchmark", benchmark,
               "advance one period at a time; tick and round-trip p50/p99 in the summary");
  CLI11_PARSE(app, argc, argv);

  std::signal(SIGINT, OnInterrupt);
  try {
    const marlo::sim::Scenario scenario = marlo::sim::LoadScenario(scenario_file);
    const marlo::diagrams::WalkingSimulationConfig sim =
        marlo::sim::ToWalkingSimulationConfig(scenario);
    marlo::hw::HardwareRunOptions options;
    options.config.controller = sim.controller;
    if (!policy.empty()) options.config.controller.policy = policy;
    if (!fallback_policy.empty()) options.config.controller.fallback_policy = fallback_policy;
    options.config.speed_profile = sim.speed_profile;
    if (speed) options.config.speed_profile = {{0.0, *speed}};
    options.config.log_period = sim.log_period;
    options.config.hardware.robot = robot;
    options.config.hardware.period = sim.controller.period;
    options.config.hardware.clock = lockstep ? marlo::systems::HardwareClock::kLockStep
                                             : marlo::systems::HardwareClock::kRealTime;
    options.config.hardware.watchdog_timeout = 1e-3 * watchdog_ms;
    options.duration = duration;
    options.out_dir = out_dir;
    options.benchmark = benchmark;
    options.interrupt = &g_interrupted;
    const marlo::hw::HardwareRunResult result = marlo::hw::RunHardware(options);
    for (const auto& path : result.written)
      std::cerr << "marlo-hw: wrote " << path.string() << "\n";
    std::cout << marlo::hw::HardwareSummaryToLine(result.summary) << std::endl;
    return result.summary.error.empty() ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "marlo-hw: " << e.what() << "\n";
    return 1;
  }
}
