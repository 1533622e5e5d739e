#pragma once
// Replays a robot log as a video: resamples the log at the video frame rate,
// poses MARLO at each frame time, renders off-screen and encodes with ffmpeg;
// optionally writes every Nth frame as a PNG still. What `marlo-render` runs,
// and what a simulation app calls to write a video at the end of a run.

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "plants/model/robot_description.h"
#include "plants/terrain/terrain.h"
#include "render/render_options.h"
#include "render/robot_log.h"

namespace marlo::render {

struct LogVideoOptions {
  RenderOptions render;  // width and height must be even for the video
  double fps = 30;
  std::filesystem::path output;      // .mp4 (or any container ffmpeg knows); empty: no video
  int png_every = 0;                 // > 0: a still of every Nth frame (frame 0 first)
  std::filesystem::path png_folder;  // empty: the output's folder
  std::string ffmpeg = "ffmpeg";
  int crf = 20;
  std::optional<double> start_time;  // default: the log's first time
  std::optional<double> end_time;    // default: the log's last time
  // Called after each frame with (frames done, frames in total).
  std::function<void(int, int)> progress;
  // When `*interrupt` turns true (a signal handler), the job stops after the
  // current frame with an error and leaves no partial video behind.
  const std::atomic<bool>* interrupt = nullptr;
};

struct LogVideoResult {
  int frames = 0;
  double render_seconds = 0;  // wall time inside OffscreenRenderer::Render
  double total_seconds = 0;   // wall time of the whole job, encoding included
  std::vector<std::filesystem::path> stills;
  std::vector<std::string> warnings;  // the renderer's (OffscreenRenderer::warnings)
};

// Name of the still of frame `index`: "<output stem>_<index, 6 digits>.png".
std::filesystem::path StillPath(const std::filesystem::path& folder,
                                const std::filesystem::path& output, int index);

// Throws std::invalid_argument for bad options (odd sizes, fps, times outside
// the log) and passes on the renderer's and the video writer's errors. On any
// error the output video is not created (or left as it was).
LogVideoResult RenderLogVideo(const plants::RobotDescription& robot, const plants::Terrain* terrain,
                              const RobotLog& log, const LogVideoOptions& options);

}  // namespace marlo::render
