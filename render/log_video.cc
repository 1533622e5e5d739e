#include "render/log_video.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "render/ffmpeg_video_writer.h"
#include "render/offscreen_renderer.h"
#include "render/png_writer.h"
#include "render/robot_pose.h"
#include "render/terrain_surface.h"

namespace marlo::render {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::filesystem::path StillPath(const std::filesystem::path& folder,
                                const std::filesystem::path& output, int index) {
  char number[16];
  std::snprintf(number, sizeof number, "%06d", index);
  const std::string stem = output.empty() ? "frame" : output.stem().string();
  return folder / (stem + "_" + number + ".png");
}

LogVideoResult RenderLogVideo(const plants::RobotDescription& robot, const plants::Terrain* terrain,
                              const RobotLog& log, const LogVideoOptions& options) {
  const auto job_start = std::chrono::steady_clock::now();
  if (options.output.empty() && options.png_every <= 0) {
    throw std::invalid_argument("RenderLogVideo: neither a video output nor PNG stills requested");
  }
  if (options.png_every < 0) {
    throw std::invalid_argument("RenderLogVideo: png_every is " +
                                std::to_string(options.png_every) + ", expected >= 0");
  }
  const double start = options.start_time.value_or(log.start_time());
  const double end = options.end_time.value_or(log.end_time());
  if (start < log.start_time() - 1e-9 || end > log.end_time() + 1e-9 || end < start) {
    std::ostringstream message;
    message << "RenderLogVideo: time window [" << start << ", " << end
            << "] s is not inside the log's [" << log.start_time() << ", " << log.end_time()
            << "] s";
    throw std::invalid_argument(message.str());
  }
  const std::vector<double> times = FrameTimes(start, end, options.fps);

  RenderOptions render_options = options.render;
  if (terrain != nullptr) UseTerrainSampling(*terrain, &render_options);
  // Start the encoder first: option and ffmpeg errors surface before any
  // rendering work.
  std::unique_ptr<FfmpegVideoWriter> writer;
  if (!options.output.empty()) {
    writer = std::make_unique<FfmpegVideoWriter>(options.output,
                                                 VideoOptions{.width = render_options.width,
                                                              .height = render_options.height,
                                                              .fps = options.fps,
                                                              .ffmpeg = options.ffmpeg,
                                                              .crf = options.crf});
  }
  OffscreenRenderer renderer(robot, terrain != nullptr ? SurfaceOf(*terrain) : TerrainSurface{},
                             render_options);
  const std::filesystem::path still_folder =
      !options.png_folder.empty()
          ? options.png_folder
          : (options.output.parent_path().empty() ? std::filesystem::path(".")
                                                  : options.output.parent_path());

  LogVideoResult result;
  result.warnings = renderer.warnings();
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (options.interrupt != nullptr && options.interrupt->load()) {
      // The writer's destructor stops ffmpeg and removes its temporary file.
      throw std::runtime_error("interrupted after " + std::to_string(k) + " of " +
                               std::to_string(times.size()) + " frames; no video written");
    }
    const RobotLogSample sample = log.At(times[k]);
    const SceneFrame frame =
        MakeMarloSceneFrame(robot, sample.time, sample.torso_pose(), sample.motor_angles,
                            sample.commanded_speed, sample.measured_speed);
    const auto render_start = std::chrono::steady_clock::now();
    const Image image = renderer.Render(frame);
    result.render_seconds += SecondsSince(render_start);
    if (writer) writer->WriteFrame(image);
    if (options.png_every > 0 && k % static_cast<std::size_t>(options.png_every) == 0) {
      result.stills.push_back(StillPath(still_folder, options.output, static_cast<int>(k)));
      WritePng(result.stills.back(), image);
    }
    ++result.frames;
    if (options.progress) options.progress(result.frames, static_cast<int>(times.size()));
  }
  if (writer) writer->Finish();
  result.total_seconds = SecondsSince(job_start);
  return result;
}

}  // namespace marlo::render
