#pragma once
// Runs a scenario end to end: builds the walking simulation
// (diagrams::MakeWalkingSimulation), sets the fall monitor, simulates and
// writes the outputs. What `marlo-sim` does, and what the acceptance tests
// run, so both take the same path.
//
// Outputs in RunOptions::out_dir (when set):
//   diagram.dot (+ diagram.png where Graphviz is installed), written first;
//   log.csv, the log sink's samples, streamed to log.csv.partial as the run
//   goes (bounded memory whatever the duration) and renamed when complete;
//   summary.json, the RunSummary (apps/marlo_sim/run_summary.h), built as the
//   samples arrive.
// A previous run's log.csv and summary.json are removed first, so no file
// left in the folder looks like this run's unless it is. An exception during
// the run or an interrupt does not lose the run: the log so far and a summary
// whose "error" says what happened are still written; a log that cannot be
// written (a full disk) still leaves the summary, whose "error" says so.
// Every file is written atomically.

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "apps/marlo_sim/run_summary.h"
#include "apps/marlo_sim/scenario.h"
#include "systems/primitives/vector_log_sink.h"

namespace marlo::sim {

struct RunOptions {
  std::filesystem::path out_dir;   // empty: write nothing
  std::optional<double> duration;  // s; overrides the scenario's
  double realtime_rate = 0;        // 0: as fast as possible; 1: wall-clock pace
  // Advance one control period at a time and time each (tick_p50_us,
  // tick_p99_us in the summary).
  bool benchmark = false;
  bool render_diagram_png = true;
  // Set (e.g. by a signal handler) to stop the run at the next step, or
  // within 50 ms while real-time pacing sleeps.
  const std::atomic<bool>* interrupt = nullptr;
  // The signal that set `interrupt`, named in the summary's error (0: none).
  const std::atomic<int>* interrupt_signal = nullptr;
  // Keep the log's samples in RunResult::log (memory grows with the run);
  // false keeps none: the summary and log.csv are built as the run goes.
  bool keep_log = true;
  // Called about every progress_interval_s of wall time with the simulated
  // time reached and the run's duration (empty: no progress reports).
  std::function<void(double time, double duration)> progress;
  double progress_interval_s = 10;
  SummaryOptions summary;
};

struct RunResult {
  RunSummary summary;
  std::vector<std::filesystem::path> written;  // files written, in order
  // The log sink's samples (RunOptions::keep_log) and their column names (as
  // in log.csv, without "time"), for callers that look closer than the summary.
  systems::VectorLog log;
  std::vector<std::string> log_columns;
};

// Throws std::invalid_argument for a duration outside (0, kMaxScenarioDuration];
// throws (after writing summary.json with the error, when out_dir is set) if
// the simulation cannot be built; errors during the run, and a log that
// cannot be written, are reported in RunResult::summary.error instead.
RunResult RunScenario(const Scenario& scenario, const RunOptions& options = {});

}  // namespace marlo::sim
