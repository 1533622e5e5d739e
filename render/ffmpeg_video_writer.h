#pragma once
// Encodes frames to an H.264 video by piping raw RGB to the ffmpeg program:
//   ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - -c:v libx264 -pix_fmt yuv420p OUT
// The video is written to a temporary name beside the output and renamed
// over it only when ffmpeg has finished successfully.

#include <filesystem>
#include <string>

#include "render/image.h"

namespace marlo::render {

struct VideoOptions {
  int width = 640;   // must be even: yuv420p halves the chroma resolution
  int height = 480;  // must be even
  double fps = 30;
  std::string ffmpeg = "ffmpeg";  // program name (searched on PATH) or path
  int crf = 20;                   // x264 quality, 0 (lossless) to 51
  std::string preset = "veryfast";
  void Validate() const;  // throws std::invalid_argument naming the field
};

class FfmpegVideoWriter {
 public:
  // Starts ffmpeg. Throws std::invalid_argument for bad options (an odd size
  // names the dimension) and std::runtime_error if the output folder does not
  // exist or the program cannot be started (e.g. not installed).
  FfmpegVideoWriter(std::filesystem::path output, VideoOptions options);
  // If Finish() was not called (or failed) ffmpeg is stopped and the
  // temporary file removed: the output is never left half-written.
  ~FfmpegVideoWriter();
  FfmpegVideoWriter(const FfmpegVideoWriter&) = delete;
  FfmpegVideoWriter& operator=(const FfmpegVideoWriter&) = delete;

  // Throws std::invalid_argument if the size differs from the options and
  // std::runtime_error with ffmpeg's own error output if ffmpeg has quit.
  void WriteFrame(const Image& frame);
  // Closes the stream, waits for ffmpeg and renames the file into place.
  // Throws std::runtime_error with ffmpeg's exit status and error output if
  // it failed.
  void Finish();

  int frames_written() const { return frames_written_; }
  const std::filesystem::path& output() const { return output_; }

 private:
  void Abort();
  std::string ErrorOutput() const;

  std::filesystem::path output_;
  std::filesystem::path temporary_;
  std::filesystem::path error_log_;
  VideoOptions options_;
  int pipe_ = -1;  // ffmpeg's stdin
  int pid_ = -1;
  int frames_written_ = 0;
  bool finished_ = false;
};

}  // namespace marlo::render
