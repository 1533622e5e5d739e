// marlo-sim: runs a walking scenario (models/scenarios/*.yaml,
// docs/simulation.md) and writes DIR/log.csv, DIR/diagram.dot (+ .png) and
// DIR/summary.json; the summary is also the last line printed.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>

#include "apps/marlo_sim/scenario.h"
#include "apps/marlo_sim/scenario_runner.h"

#ifdef MARLO_SIM_WITH_VIDEO
#include "plants/model/urdf_loader.h"
#include "render/log_video.h"
#include "render/robot_log.h"
#endif

namespace {

constexpr double kMinRealtimeRate = 1e-3;  // --realtime; slower shows nothing moving
constexpr double kMaxRealtimeRate = 1e3;

// Lock-free, so the signal handler may store to them.
std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

extern "C" void OnStopSignal(int signal) {
  g_signal.store(signal);
  g_interrupted.store(true);
}

// SIGINT (Ctrl-C), SIGTERM (a batch system's stop) and SIGHUP (a closed
// terminal) all end the run at the next step with its log and summary.
void HandleStopSignals() {
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) sigaction(signal, &action, nullptr);
}

// The whole text as a number; NaN when it is none (every check below refuses NaN).
double ParseNumber(const std::string& text) {
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::string CheckDuration(const std::string& text) {
  const double duration = ParseNumber(text);
  if (duration > 0 && duration <= marlo::sim::kMaxScenarioDuration) return "";
  return "expected a number of seconds in (0, " +
         std::to_string(static_cast<int>(marlo::sim::kMaxScenarioDuration)) +
         "] (the scenario limit), found " + text;
}

// 0 (as fast as possible) or a pace the wall clock can show.
std::string CheckRealtimeRate(const std::string& text) {
  const double rate = ParseNumber(text);
  if (rate == 0 || (rate >= kMinRealtimeRate && rate <= kMaxRealtimeRate)) return "";
  char range[64];
  std::snprintf(range, sizeof(range), "[%g, %g]", kMinRealtimeRate, kMaxRealtimeRate);
  return "expected 0 (as fast as possible) or a rate in " + std::string(range) + ", found " + text;
}

void ReportProgress(double time, double duration) {
  std::fprintf(stderr, "marlo-sim: t = %.1f of %.1f s (%.0f %%)\n", time, duration,
               100.0 * time / duration);
}

#ifdef MARLO_SIM_WITH_VIDEO
// --video: the renderer's log replay (render/log_video.h) on the finished log.
void RenderVideo(const marlo::sim::Scenario& scenario, const std::filesystem::path& out_dir,
                 const std::filesystem::path& video) {
  const auto robot = marlo::plants::LoadRobotDescription(scenario.urdf);
  const auto log = marlo::render::RobotLog::ReadCsv(out_dir / "log.csv");
  marlo::render::LogVideoOptions options;
  options.output = video.is_absolute() ? video : out_dir / video;
  const auto result = marlo::render::RenderLogVideo(robot, &scenario.terrain, log, options);
  for (const std::string& warning : result.warnings)
    std::cerr << "marlo-sim: warning: " << warning << "\n";
  std::cerr << "marlo-sim: wrote " << options.output.string() << " (" << result.frames
            << " frames, " << result.total_seconds << " s)\n";
}
#endif

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs a MARLO walking scenario: plant, terrain, speed profile, pushes, policy"};
  std::string scenario_file, out_dir;
  std::optional<double> duration;
  double realtime = 0;
  bool benchmark = false;
  std::string video;
  app.add_option("--scenario", scenario_file, "scenario file (YAML, docs/simulation.md)")
      ->required();
  app.add_option("--out", out_dir, "output folder (created if missing)")
      ->required()
      ->check(CLI::Validator(
          [](const std::string& text) {
            return text.empty() ? std::string("expected a folder, found an empty string")
                                : std::string();
          },
          "FOLDER"));
  app.add_option("--duration", duration,
                 "simulated seconds (overrides the scenario's; at most " +
                     std::to_string(static_cast<int>(marlo::sim::kMaxScenarioDuration)) + ")")
      ->check(CLI::Validator(CheckDuration, "SECONDS"));
  app.add_option("--realtime", realtime,
                 "pace to the wall clock at this rate (0: as fast as possible)")
      ->check(CLI::Validator(CheckRealtimeRate, "0|RATE"))
      ->capture_default_str();
  app.add_flag("--benchmark", benchmark,
               "time every control period of the closed loop (tick_p50_us, tick_p99_us)");
  // The video hook: a finished run's log replayed by the renderer.
  app.add_option("--video", video, "also render the run to this video file (relative: in --out)");
  CLI11_PARSE(app, argc, argv);

  HandleStopSignals();
  try {
    const marlo::sim::Scenario scenario = marlo::sim::LoadScenario(scenario_file);
    marlo::sim::RunOptions options;
    options.out_dir = out_dir;
    options.duration = duration;
    options.realtime_rate = realtime;
    options.benchmark = benchmark;
    options.interrupt = &g_interrupted;
    options.interrupt_signal = &g_signal;
    options.keep_log = false;  // streamed to log.csv: bounded memory whatever the duration
    options.progress = ReportProgress;
    const marlo::sim::RunResult result = marlo::sim::RunScenario(scenario, options);
    for (const auto& path : result.written)
      std::cerr << "marlo-sim: wrote " << path.string() << "\n";
    bool video_failed = false;
    if (!video.empty()) {
#ifdef MARLO_SIM_WITH_VIDEO
      // A failed video loses nothing: the log and the summary are written.
      try {
        RenderVideo(scenario, out_dir, video);
      } catch (const std::exception& e) {
        std::cerr << "marlo-sim: --video: " << e.what() << "\n";
        video_failed = true;
      }
#else
      std::cerr << "marlo-sim: --video: this build has no renderer (render/); run marlo-render "
                   "on "
                << out_dir << "/log.csv\n";
      video_failed = true;
#endif
    }
    std::cout << marlo::sim::SummaryToLine(result.summary) << std::endl;
    if (!result.summary.error.empty()) return 2;
    if (result.summary.fell) return 3;
    return video_failed ? 4 : 0;
  } catch (const std::exception& e) {
    std::cerr << "marlo-sim: " << e.what() << "\n";
    return 1;
  }
}
