// marlo-sim: runs a walking scenario (models/scenarios/*.yaml,
// docs/simulation.md) and writes DIR/log.csv, DIR/diagram.dot (+ .png) and
// DIR/summary.json; the summary is also the last line printed.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>
#include <optional>

#include "apps/marlo_sim/scenario.h"
#include "apps/marlo_sim/scenario_runner.h"

#ifdef MARLO_SIM_WITH_VIDEO
#include "plants/model/urdf_loader.h"
#include "render/log_video.h"
#include "render/robot_log.h"
#endif

namespace {

// Lock-free, so the signal handler may store to it.
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void OnInterrupt(int) { g_interrupted.store(true); }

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
  app.add_option("--out", out_dir, "output folder (created if missing)")->required();
  app.add_option("--duration", duration, "simulated seconds (overrides the scenario's)")
      ->check(CLI::PositiveNumber);
  app.add_option("--realtime", realtime,
                 "pace to the wall clock at this rate (0: as fast as possible)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_flag("--benchmark", benchmark,
               "time every control period of the closed loop (tick_p50_us, tick_p99_us)");
  // The video hook: a finished run's log replayed by the renderer.
  app.add_option("--video", video, "also render the run to this video file (relative: in --out)");
  CLI11_PARSE(app, argc, argv);

  std::signal(SIGINT, OnInterrupt);
  try {
    const marlo::sim::Scenario scenario = marlo::sim::LoadScenario(scenario_file);
    marlo::sim::RunOptions options;
    options.out_dir = out_dir;
    options.duration = duration;
    options.realtime_rate = realtime;
    options.benchmark = benchmark;
    options.interrupt = &g_interrupted;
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
