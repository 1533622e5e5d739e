#pragma once
// Runs the hardware diagram (diagrams/hardware_diagram.h) against a robot or
// marlo-robot-emulator: what `marlo-hw` does, shared with its tests.
//
// Every way out of the run (its end, an interrupt, an error, a lock-step
// timeout) ends in MarloHardwareIo::SafeStop: damping commands for
// stop_damping_s, then estop.
//
// Outputs in out_dir (when set), written atomically, also after an error or
// an interrupt: diagram.dot, log.csv (WalkingLogColumns(), ground-truth
// columns NaN, then HardwareLogColumns()), summary.json (HardwareRunSummary).

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "diagrams/hardware_diagram.h"
#include "systems/primitives/vector_log_sink.h"

namespace marlo::hw {

struct HardwareRunOptions {
  diagrams::HardwareDiagramConfig config;
  double duration = 10;  // s of robot time
  std::filesystem::path out_dir;
  // Advance one period at a time and keep each tick's wall time and round
  // trip (summary: tick_*_us, round_trip_*_us); after the run's estop, time
  // `ping_count` connect requests from a socket of its own (ping_*_us): a
  // connect request restarts the robot's command numbering, so none is
  // sent while the run commands it.
  bool benchmark = false;
  int ping_count = 1000;
  double stop_damping_s = 0.5;  // damping before the estop, on every way out
  // Called every status_period of robot time (the operator's status line):
  // the block's status, the supervisor's mode and the last step's speed.
  std::function<void(const systems::HardwareStatus&, const std::string& supervisor_mode,
                     double v_measured)>
      on_status;
  double status_period = 0.2;                    // s
  const std::atomic<bool>* interrupt = nullptr;  // set (e.g. on SIGINT) to stop at the next step
};

struct HardwareRunSummary {
  bool started = false;  // the robot answered the connect request (else nothing ran)
  std::string robot;
  std::string clock;      // "lock-step" | "real time"
  double duration_s = 0;  // robot time reached
  double wall_time_s = 0;
  double realtime_factor = 0;
  long steps = 0;                       // the controller's step index at the end
  double mean_speed_last_step_mps = 0;  // v_measured at the end
  double max_motor_torque_nm = 0;
  std::string supervisor_mode;  // at the end
  std::string supervisor_reason;
  systems::HardwareStatus hardware;          // at the end, after the stop
  std::vector<systems::FaultRecord> faults;  // every fault, oldest first
  systems::SafeStopReport stop;
  std::optional<double> tick_p50_us, tick_p99_us, round_trip_p50_us, round_trip_p99_us;
  // --benchmark: the protocol's own round trip, connect request to answer
  // (the robot answers it without stepping), before the run.
  std::optional<double> ping_p50_us, ping_p99_us;
  // The control loop's timing (real time, without --benchmark): the wall
  // interval between consecutive updates against the period, |dt - period|
  // percentiles, and missed periods (an interval of n periods, n >= 2
  // rounded, misses n - 1).
  std::optional<double> period_jitter_p50_us, period_jitter_p99_us, period_jitter_p999_us,
      period_jitter_max_us;
  std::optional<long> missed_periods;
  std::string error;  // empty when the run ended normally
};

struct HardwareRunResult {
  HardwareRunSummary summary;
  systems::VectorLog log;
  systems::VectorLog hardware_log;  // HardwareLogColumns(), the log's instants
  std::vector<std::filesystem::path> written;
};

// Throws if the diagram cannot be built; errors during the run (a lost
// robot in lock-step) end it and are reported in summary.error.
HardwareRunResult RunHardware(const HardwareRunOptions& options);

std::string HardwareSummaryToJson(const HardwareRunSummary& summary);
std::string HardwareSummaryToLine(const HardwareRunSummary& summary);
// One line for the operator: "fault watchdog at t = 1.234 s for 0.030 s (damping): ...".
std::string FaultToLine(const systems::FaultRecord& fault);

}  // namespace marlo::hw
