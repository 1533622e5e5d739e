// marlo-hw: the walking controller against the robot (or
// marlo-robot-emulator) through the hardware I/O block; writes DIR/log.csv,
// DIR/diagram.dot and DIR/summary.json (docs/hardware.md).
#include <sched.h>
#include <sys/mman.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/marlo_hw/hardware_runner.h"
#include "apps/marlo_hw/operator_console.h"
#include "apps/marlo_sim/controller_scenario.h"

namespace {

std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);
extern "C" void OnInterrupt(int) { g_interrupted.store(true); }

std::string Number(double x) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", x);
  return text;
}

// A number in (lo, hi] or [lo, hi], its message in %g (not 309 digits).
CLI::Validator InRange(double lo, double hi, bool open_low, const std::string& unit) {
  const std::string range = (open_low ? "(" : "[") + Number(lo) + ", " + Number(hi) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0;
        std::size_t used = 0;
        try {
          value = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        const bool low_ok = open_low ? value > lo : value >= lo;
        if (used != text.size() || !low_ok || !(value <= hi)) {
          return "expected a number in " + range + " " + unit + ", found " + text;
        }
        return "";
      },
      "NUMBER in " + range + " " + unit);
}

// SCHED_FIFO and locked memory where permitted; says what it got.
void RequestRealtimePriority(int priority) {
  sched_param param{};
  param.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &param) == 0) {
    std::cerr << "marlo-hw: --realtime-priority: SCHED_FIFO priority " << priority << "\n";
  } else {
    std::cerr << "marlo-hw: --realtime-priority: SCHED_FIFO not permitted (" << std::strerror(errno)
              << "): running at the normal priority\n";
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    std::cerr << "marlo-hw: --realtime-priority: memory locked (mlockall)\n";
  } else {
    std::cerr << "marlo-hw: --realtime-priority: mlockall not permitted (" << std::strerror(errno)
              << "): memory may be paged\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs the MARLO walking controller against the robot over UDP"};
  std::string robot = "127.0.0.1:7700", out_dir, policy, fallback_policy;
  std::string scenario_file =
      (marlo::sim::DefaultModelsDir() / "scenarios" / "planar_walk_0.8.yaml").string();
  std::optional<double> speed;
  double duration = 10, watchdog_ms = 20, stop_damping = 0.5;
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
      ->check(InRange(-marlo::sim::kMaxScenarioSpeed, marlo::sim::kMaxScenarioSpeed, false, "m/s"));
  app.add_option("--duration", duration, "seconds of robot time")
      ->check(InRange(0, marlo::sim::kMaxScenarioDuration, true, "s"))
      ->capture_default_str();
  app.add_option("--stop-damping-s", stop_damping,
                 "on every way out: damping commands for this long, then estop")
      ->check(InRange(0, 60, false, "s"))
      ->capture_default_str();
  app.add_option("--out", out_dir, "output folder (created if missing)")->required();
  app.add_flag("--lockstep", lockstep,
               "one robot period per command, waiting for each answer (default: real time)");
  app.add_option("--watchdog-ms", watchdog_ms, "stale sensor data after this many ms: damping")
      ->check(InRange(0, 10000, true, "ms"))
      ->capture_default_str();
  bool realtime_priority = false;
  app.add_flag(
      "--realtime-priority", realtime_priority,
      "run the control loop under SCHED_FIFO (priority 80) with mlockall, where permitted");
  bool console = false;
  std::string operator_udp;
  app.add_flag("--console", console,
               "operator keys from this terminal (w walk, s stand, +/- speed, d damping, "
               "e/space e-stop, q quit) and a live status line");
  app.add_option("--operator-udp", operator_udp,
                 "HOST:PORT to take operator messages on (\"MRLO-OP 1 walk\", ...)");
  app.add_flag("--benchmark", benchmark,
               "advance one period at a time; tick and round-trip p50/p99 in the summary");
  // Exit status (docs/hardware.md): 0 the run ended normally (and --help),
  // 1 nothing could run (bad arguments, no robot), 2 the run ended with an error.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  for (const auto& [flag, path] :
       {std::pair{"--policy", &policy}, std::pair{"--fallback-policy", &fallback_policy}}) {
    std::error_code error;
    if (!path->empty() && !std::filesystem::is_regular_file(*path, error)) {
      std::cerr << "marlo-hw: " << flag << ": no such file: " << *path << "\n";
      return 1;
    }
  }

  std::signal(SIGINT, OnInterrupt);
  if (realtime_priority) RequestRealtimePriority(80);
  try {
    const marlo::sim::ControllerScenario scenario =
        marlo::sim::LoadControllerScenario(scenario_file, marlo::sim::DefaultModelsDir());
    marlo::hw::HardwareRunOptions options;
    options.config.controller = marlo::sim::ToWalkingControllerConfig(scenario);
    if (!policy.empty()) options.config.controller.policy = policy;
    if (!fallback_policy.empty()) options.config.controller.fallback_policy = fallback_policy;
    options.config.speed_profile = scenario.speed_profile;
    if (speed) options.config.speed_profile = {{0.0, *speed}};
    options.config.log_period = scenario.log_period;
    options.config.hardware.robot = robot;
    options.config.hardware.period = options.config.controller.period;
    options.config.hardware.clock = lockstep ? marlo::systems::HardwareClock::kLockStep
                                             : marlo::systems::HardwareClock::kRealTime;
    options.config.hardware.watchdog_timeout = 1e-3 * watchdog_ms;
    // With the status line on, a fault line first clears it.
    const bool status_line = console || !operator_udp.empty();
    options.config.hardware.on_fault_end = [status_line](const marlo::systems::FaultRecord& fault) {
      std::cerr << (status_line ? "\r\x1b[K" : "") << "marlo-hw: " << marlo::hw::FaultToLine(fault)
                << std::endl;
    };
    options.stop_damping_s = stop_damping;
    // The operator console replaces the speed profile (docs/hardware.md).
    std::unique_ptr<marlo::hw::OperatorConsole> operator_console;
    if (console || !operator_udp.empty()) {
      operator_console = std::make_unique<marlo::hw::OperatorConsole>(
          options.config.speed_profile.front().speed, &g_interrupted);
      if (console) operator_console->StartKeyboard(0);
      if (!operator_udp.empty()) {
        operator_console->StartUdp(operator_udp);
        std::cerr << "marlo-hw: operator messages on "
                  << operator_console->udp_address()->ToString() << "\n";
      }
      marlo::hw::OperatorConsole* live = operator_console.get();
      options.config.operator_command = [live](double) { return live->Command(); };
      options.config.operator_request = [live] { return live->Request(); };
      options.on_status = [live](const marlo::systems::HardwareStatus& hardware,
                                 const std::string& mode, double v_measured) {
        std::cerr << "\r"
                  << marlo::hw::OperatorStatusLine(live->state(), mode, v_measured, hardware)
                  << "\x1b[K" << std::flush;
      };
    }
    options.duration = duration;
    options.out_dir = out_dir;
    options.benchmark = benchmark;
    options.interrupt = &g_interrupted;
    const marlo::hw::HardwareRunResult result = marlo::hw::RunHardware(options);
    if (operator_console) {
      operator_console->Stop();
      std::cerr << "\n";
    }
    for (const auto& path : result.written)
      std::cerr << "marlo-hw: wrote " << path.string() << "\n";
    std::cout << marlo::hw::HardwareSummaryToLine(result.summary) << std::endl;
    if (!result.summary.started) return 1;
    return result.summary.error.empty() ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "marlo-hw: " << e.what() << "\n";
    return 1;
  }
}
