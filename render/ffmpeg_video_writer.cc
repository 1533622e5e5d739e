#include "render/ffmpeg_video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "render/atomic_file.h"

extern char** environ;

namespace marlo::render {
namespace {

std::string FormatFps(double fps) {
  std::ostringstream text;
  text.precision(10);
  text << fps;
  return text.str();
}

// Writes all of `size` bytes to a pipe whose reader may have died. SIGPIPE is
// blocked on this thread for the write and a pending one discarded, so a dead
// ffmpeg becomes an EPIPE error here instead of killing the process.
bool WriteAll(int fd, const std::uint8_t* data, std::size_t size) {
  sigset_t pipe_signal, previous;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, &previous);
  bool ok = true;
  while (size > 0) {
    const ssize_t written = ::write(fd, data, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      ok = false;
      break;
    }
    data += written;
    size -= static_cast<std::size_t>(written);
  }
  if (!ok && errno == EPIPE) {
    const timespec no_wait{0, 0};
    sigtimedwait(&pipe_signal, nullptr, &no_wait);
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return ok;
}

}  // namespace

void VideoOptions::Validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("video: " + what); };
  if (width <= 0 || height <= 0) {
    fail("size " + std::to_string(width) + "x" + std::to_string(height) + " must be positive");
  }
  if (width % 2 != 0) {
    fail("width " + std::to_string(width) +
         " is odd; H.264 with yuv420p needs even width and height");
  }
  if (height % 2 != 0) {
    fail("height " + std::to_string(height) +
         " is odd; H.264 with yuv420p needs even width and height");
  }
  if (!(fps > 0) || !std::isfinite(fps) || fps > 1000) {
    fail("fps " + std::to_string(fps) + " must be in (0, 1000]");
  }
  if (crf < 0 || crf > 51) fail("crf " + std::to_string(crf) + " must be in [0, 51]");
  if (ffmpeg.empty()) fail("no ffmpeg program given");
}

FfmpegVideoWriter::FfmpegVideoWriter(std::filesystem::path output, VideoOptions options)
    : output_(std::move(output)), options_(std::move(options)) {
  options_.Validate();
  const std::filesystem::path folder =
      output_.parent_path().empty() ? std::filesystem::path(".") : output_.parent_path();
  if (!std::filesystem::is_directory(folder)) {
    throw std::runtime_error("video " + output_.string() + ": the folder " + folder.string() +
                             " does not exist");
  }
  temporary_ = TemporarySiblingPath(output_);
  error_log_ = TemporarySiblingPath(output_.string() + ".ffmpeg-log");

  std::vector<std::string> arguments = {
      options_.ffmpeg,
      "-hide_banner",
      "-loglevel",
      "error",
      "-nostdin",
      "-y",
      "-f",
      "rawvideo",
      "-pix_fmt",
      "rgb24",
      "-s",
      std::to_string(options_.width) + "x" + std::to_string(options_.height),
      "-r",
      FormatFps(options_.fps),
      "-i",
      "-",
      "-c:v",
      "libx264",
      "-preset",
      options_.preset,
      "-crf",
      std::to_string(options_.crf),
      "-pix_fmt",
      "yuv420p"};
  const std::string extension = output_.extension().string();
  if (extension == ".mp4" || extension == ".mov") {
    // The index at the front lets players start before the whole file loads.
    arguments.insert(arguments.end(), {"-movflags", "+faststart"});
  }
  arguments.push_back(temporary_.string());
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("video: pipe() failed: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, error_log_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int spawned =
      posix_spawnp(&pid, options_.ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (spawned != 0) {
    ::close(fds[1]);
    std::filesystem::remove(error_log_);
    throw std::runtime_error("video: cannot start the ffmpeg program '" + options_.ffmpeg +
                             "': " + std::strerror(spawned) +
                             (spawned == ENOENT ? " (install the Debian package 'ffmpeg')" : ""));
  }
  pid_ = pid;
  pipe_ = fds[1];
}

FfmpegVideoWriter::~FfmpegVideoWriter() {
  if (!finished_) Abort();
  std::error_code ignored;
  std::filesystem::remove(error_log_, ignored);
}

std::string FfmpegVideoWriter::ErrorOutput() const {
  std::ifstream log(error_log_);
  std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text.empty() ? "(no error output)" : text;
}

void FfmpegVideoWriter::Abort() {
  if (pipe_ >= 0) {
    ::close(pipe_);
    pipe_ = -1;
  }
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void FfmpegVideoWriter::WriteFrame(const Image& frame) {
  if (finished_ || pipe_ < 0) throw std::logic_error("video: WriteFrame after Finish");
  if (frame.width != options_.width || frame.height != options_.height ||
      frame.rgb.size() != static_cast<std::size_t>(frame.width) * frame.height * 3) {
    throw std::invalid_argument(
        "video " + output_.string() + ": frame " + std::to_string(frames_written_) + " is " +
        std::to_string(frame.width) + "x" + std::to_string(frame.height) + ", expected " +
        std::to_string(options_.width) + "x" + std::to_string(options_.height));
  }
  if (!WriteAll(pipe_, frame.rgb.data(), frame.rgb.size())) {
    const int write_errno = errno;
    // ffmpeg has most likely quit: collect its status and say why.
    ::close(pipe_);
    pipe_ = -1;
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    finished_ = true;
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
    throw std::runtime_error("video " + output_.string() + ": ffmpeg stopped reading at frame " +
                             std::to_string(frames_written_) + " (" + std::strerror(write_errno) +
                             "); its error output: " + ErrorOutput());
  }
  ++frames_written_;
}

void FfmpegVideoWriter::Finish() {
  if (finished_) throw std::logic_error("video: Finish called twice");
  finished_ = true;
  ::close(pipe_);
  pipe_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
    const std::string how = WIFEXITED(status)
                                ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                : "was killed by signal " + std::to_string(WTERMSIG(status));
    throw std::runtime_error("video " + output_.string() + ": ffmpeg " + how +
                             "; its error output: " + ErrorOutput());
  }
  std::error_code error;
  std::filesystem::rename(temporary_, output_, error);
  if (error) {
    std::filesystem::remove(temporary_, error);
    throw std::runtime_error("video " + output_.string() + ": renaming " + temporary_.string() +
                             " failed: " + error.message());
  }
}

}  // namespace marlo::render
