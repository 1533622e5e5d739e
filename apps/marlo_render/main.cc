// marlo-render: replays a simulation log as an H.264 video (and PNG stills),
// rendered off-screen with no display. docs/rendering.md has the options and
// the log columns.
//
//   marlo-render --log out/log.csv --scenario models/scenarios/flat.yaml --out walk.mp4
//   marlo-render --benchmark 300 --width 1280 --height 720

#include <sys/resource.h>
#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/marlo_render/synthetic_walk.h"
#include "plants/model/marlo_kinematics.h"
#include "plants/model/models_folder.h"
#include "plants/model/urdf_loader.h"
#include "plants/terrain/terrain.h"
#include "plants/terrain/terrain_yaml.h"
#include "render/log_video.h"
#include "render/offscreen_renderer.h"
#include "render/robot_pose.h"
#include "render/terrain_surface.h"

namespace {

using marlo::plants::Terrain;
namespace render = marlo::render;

// A path named in a scenario: relative to the scenario's folder, else to the
// models folder (MARLO_MODELS_DIR, default the source tree's models/), the
// way marlo-sim resolves it.
std::filesystem::path ResolveScenarioPath(const std::filesystem::path& scenario,
                                          const std::string& key, const std::string& value) {
  const std::filesystem::path named(value);
  if (named.is_absolute()) return named;
  const std::filesystem::path folder =
      scenario.parent_path().empty() ? std::filesystem::path(".") : scenario.parent_path();
  const std::filesystem::path beside = folder / named;
  if (std::filesystem::exists(beside)) return beside;
  const std::filesystem::path models = marlo::plants::ShippedModelsFolder();
  if (std::filesystem::exists(models / named)) return models / named;
  throw std::runtime_error("scenario " + scenario.string() + ": " + key + " '" + value +
                           "' found neither in " + folder.string() + " nor in " + models.string());
}

struct ScenarioScene {
  Terrain terrain;
  std::optional<std::filesystem::path> urdf;
};

// What the renderer needs from a scenario file (docs/simulation.md): its
// `terrain:` block (the schema of models/terrains/) or `terrain_file:`, and
// `urdf:` if it names one. Other keys are marlo-sim's business.
ScenarioScene SceneFromScenario(const std::filesystem::path& scenario) {
  if (!std::filesystem::exists(scenario)) {
    throw std::runtime_error("scenario " + scenario.string() + ": no such file");
  }
  YAML::Node document;
  try {
    document = YAML::LoadFile(scenario.string());
  } catch (const YAML::Exception& error) {
    throw std::runtime_error("scenario " + scenario.string() + ": " + error.what());
  }
  if (!document.IsMap()) {
    throw std::runtime_error("scenario " + scenario.string() + ": expected a YAML mapping");
  }
  ScenarioScene scene;
  if (document["terrain"] && document["terrain_file"]) {
    throw std::runtime_error("scenario " + scenario.string() +
                             ": has both 'terrain' and 'terrain_file'; expected one");
  }
  if (document["terrain"]) {
    scene.terrain =
        marlo::plants::TerrainFromYamlNode(document["terrain"], scenario.string(), "terrain");
  } else if (document["terrain_file"]) {
    scene.terrain = Terrain::FromYamlFile(
        ResolveScenarioPath(scenario, "terrain_file", document["terrain_file"].as<std::string>()));
  }  // neither: flat ground, as in marlo-sim
  if (document["urdf"]) {
    scene.urdf = ResolveScenarioPath(scenario, "urdf", document["urdf"].as<std::string>());
  }
  return scene;
}

// User plus system CPU time of all the process's threads (llvmpipe renders on
// several): unlike wall time, it barely depends on what else the machine runs.
double ProcessCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

std::string LoadAverage() {
  std::ifstream file("/proc/loadavg");
  std::string one, five, fifteen;
  file >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

// Renders `frames` frames of the log (looping over it) without encoding and
// prints per-frame times: the renderer's speed alone.
int RunBenchmark(const marlo::plants::RobotDescription& robot, const Terrain& terrain,
                 const render::RobotLog& log, render::RenderOptions options, int frames,
                 double fps) {
  render::UseTerrainSampling(terrain, &options);
  render::OffscreenRenderer renderer(robot, render::SurfaceOf(terrain), options);
  const std::vector<double> times = render::FrameTimes(log.start_time(), log.end_time(), fps);
  std::vector<double> milliseconds;
  const std::string load_before = LoadAverage();
  double cpu_start = 0;
  for (int k = -5; k < frames; ++k) {  // five warm-up frames
    if (k == 0) cpu_start = ProcessCpuSeconds();
    const double t = times[static_cast<std::size_t>(std::max(k, 0)) % times.size()];
    const render::RobotLogSample sample = log.At(t);
    const render::SceneFrame frame =
        render::MakeMarloSceneFrame(robot, t, sample.torso_pose(), sample.motor_angles,
                                    sample.commanded_speed, sample.measured_speed);
    const auto start = std::chrono::steady_clock::now();
    const render::Image image = renderer.Render(frame);
    const double elapsed =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (k >= 0) milliseconds.push_back(elapsed);
    if (image.width != options.width) return 1;
  }
  const double cpu_milliseconds_per_frame = 1000 * (ProcessCpuSeconds() - cpu_start) / frames;
  std::vector<double> sorted = milliseconds;
  std::sort(sorted.begin(), sorted.end());
  auto quantile = [&](double q) {
    return sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(q * sorted.size()))];
  };
  double total = 0;
  for (double ms : milliseconds) total += ms;
  std::printf("renderer: %s\n", renderer.gl_description().c_str());
  std::printf("terrain: %s, size %dx%d, msaa %d, shadows %s, frames %d\n",
              marlo::plants::TerrainKindName(terrain.kind()), options.width, options.height,
              options.msaa_samples, options.shadows ? "on" : "off", frames);
  std::printf("terrain mesh: %zu triangles, rebuilt %d times\n", renderer.terrain_triangle_count(),
              renderer.terrain_rebuild_count());
  std::printf("load average before: %s, after: %s\n", load_before.c_str(), LoadAverage().c_str());
  std::printf("ms per frame: median %.2f, p10 %.2f, p90 %.2f, mean %.2f\n", quantile(0.5),
              quantile(0.1), quantile(0.9), total / frames);
  std::printf("fps: %.1f (median), %.1f (mean)\n", 1000 / quantile(0.5), 1000 * frames / total);
  std::printf("cpu ms per frame (all threads): %.2f\n", cpu_milliseconds_per_frame);
  return 0;
}

}  // namespace

namespace {

// SIGINT, SIGTERM and SIGHUP stop the job after the current frame, so the
// video writer can remove its temporary file (a default death leaves it).
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);
extern "C" void OnStopSignal(int) { g_interrupted.store(true); }

void HandleStopSignals() {
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) sigaction(signal, &action, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Render a MARLO simulation log to an H.264 video, off-screen (OSMesa)."};
  std::filesystem::path log_path, scenario_path, terrain_path, output, png_folder;
  std::filesystem::path urdf_path =
      marlo::plants::ShippedModelsFolder() / marlo::plants::kMarloUrdfInModels;
  render::LogVideoOptions video;
  render::RenderOptions& options = video.render;
  std::string camera_mode = "side";
  bool no_shadows = false, no_overlay = false, quiet = false;
  int benchmark_frames = 0;
  double start_time = std::nan(""), end_time = std::nan("");

  app.add_option("--log", log_path, "simulation log CSV (docs/rendering.md lists its columns)");
  app.add_option("--scenario", scenario_path, "scenario YAML; its 'terrain:' block is drawn");
  app.add_option("--terrain", terrain_path,
                 "terrain YAML (models/terrains/); overrides the scenario's");
  auto* urdf_option =
      app.add_option("--urdf", urdf_path, "robot URDF (default: the scenario's, else MARLO's)")
          ->capture_default_str();
  app.add_option("--out", output, "video file to write (.mp4); written atomically");
  app.add_option("--width", options.width, "frame width, even")->capture_default_str();
  app.add_option("--height", options.height, "frame height, even")->capture_default_str();
  app.add_option("--fps", video.fps, "video frame rate; the log is resampled to it")
      ->check(CLI::Validator(
          [](const std::string& text) {
            char* end = nullptr;
            const double fps = std::strtod(text.c_str(), &end);
            if (end != text.c_str() && *end == '\0' && fps > 0 && fps <= 1000) return std::string();
            return "expected a frame rate in (0, 1000], found " + text;
          },
          "FPS"))
      ->capture_default_str();
  app.add_option("--camera", camera_mode, "side, front or orbit")->capture_default_str();
  app.add_option("--distance", options.camera.distance, "camera distance from the torso, m")
      ->capture_default_str();
  app.add_option("--camera-height", options.camera.height, "camera height above the target, m")
      ->capture_default_str();
  app.add_option("--fov", options.camera.field_of_view_deg, "vertical field of view, degrees")
      ->capture_default_str();
  app.add_option("--orbit-period", options.camera.orbit_period, "seconds per orbit revolution")
      ->capture_default_str();
  app.add_option("--png-every", video.png_every, "also write every Nth frame as a PNG still");
  app.add_option("--png-dir", png_folder, "folder for the stills (default: the video's folder)");
  app.add_option("--msaa", options.msaa_samples, "anti-aliasing samples: 0, 2 or 4")
      ->capture_default_str();
  app.add_flag("--no-shadows", no_shadows, "do not draw the robot's shadow");
  app.add_option("--shadow-map-size", options.shadow_map_size, "shadow map texels per side")
      ->capture_default_str();
  app.add_flag("--no-overlay", no_overlay, "do not print time and speeds on the frames");
  app.add_option("--start", start_time, "first time of the log to render, s");
  app.add_option("--end", end_time, "last time of the log to render, s");
  app.add_option("--ffmpeg", video.ffmpeg, "the ffmpeg program")->capture_default_str();
  app.add_option("--crf", video.crf, "x264 quality (lower is better, 0-51)")->capture_default_str();
  app.add_option("--benchmark", benchmark_frames,
                 "render N frames without encoding and print frame times (no --out needed; "
                 "without --log a synthetic walk is used)");
  app.add_flag("--quiet", quiet, "no progress output");
  CLI11_PARSE(app, argc, argv);
  HandleStopSignals();
  video.interrupt = &g_interrupted;

  try {
    options.camera.mode = render::ParseCameraMode(camera_mode);
    options.shadows = !no_shadows;
    options.overlay = !no_overlay;
    if (!std::isnan(start_time)) video.start_time = start_time;
    if (!std::isnan(end_time)) video.end_time = end_time;
    video.output = output;
    video.png_folder = png_folder;

    Terrain terrain;  // flat at z = 0 when neither a scenario nor a terrain file is given
    if (!scenario_path.empty()) {
      const ScenarioScene scene = SceneFromScenario(scenario_path);
      terrain = scene.terrain;
      if (scene.urdf && urdf_option->count() == 0) urdf_path = *scene.urdf;
    }
    if (!terrain_path.empty()) terrain = Terrain::FromYamlFile(terrain_path);
    const marlo::plants::RobotDescription robot = marlo::plants::LoadRobotDescription(urdf_path);

    if (benchmark_frames > 0) {
      const render::RobotLog log = log_path.empty() ? marlo::apps::SyntheticWalk(10, 0.8)
                                                    : render::RobotLog::ReadCsv(log_path);
      return RunBenchmark(robot, terrain, log, options, benchmark_frames, video.fps);
    }
    if (log_path.empty()) throw std::invalid_argument("--log is required (or use --benchmark)");
    if (output.empty() && video.png_every <= 0) {
      throw std::invalid_argument("--out is required (or --png-every N for stills only)");
    }
    if (!output.empty() && (options.width % 2 != 0 || options.height % 2 != 0)) {
      throw std::invalid_argument("--width " + std::to_string(options.width) + " --height " +
                                  std::to_string(options.height) +
                                  ": H.264 with yuv420p needs even sizes");
    }
    const render::RobotLog log = render::RobotLog::ReadCsv(log_path);
    if (!quiet) {
      video.progress = [](int done, int total) {
        if (done % 30 == 0 || done == total) {
          std::fprintf(stderr, "\rmarlo-render: frame %d / %d", done, total);
          if (done == total) std::fprintf(stderr, "\n");
        }
      };
    }
    const render::LogVideoResult result = render::RenderLogVideo(robot, &terrain, log, video);
    for (const std::string& warning : result.warnings)
      std::fprintf(stderr, "marlo-render: warning: %s\n", warning.c_str());
    if (!quiet) {
      std::printf(
          "marlo-render: %d frames (%s terrain) in %.1f s, %.1f ms per frame rendering%s%s\n",
          result.frames, marlo::plants::TerrainKindName(terrain.kind()), result.total_seconds,
          1000 * result.render_seconds / result.frames, output.empty() ? "" : ", video ",
          output.string().c_str());
      if (!result.stills.empty()) {
        std::printf("marlo-render: %zu stills, first %s\n", result.stills.size(),
                    result.stills.front().string().c_str());
      }
    }
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "marlo-render: error: %s\n", error.what());
    return 1;
  }
}
