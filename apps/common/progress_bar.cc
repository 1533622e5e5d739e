#include "apps/common/progress_bar.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace marlo::apps {

std::string FormatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--";
  const int s = static_cast<int>(std::round(seconds));
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%dh%02dm", s / 3600, (s / 60) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%dm%02ds", s / 60, s % 60);
  }
  return buf;
}

ProgressBar::ProgressBar(int every_percent)
    : ProgressBar(every_percent, ::isatty(STDERR_FILENO) != 0) {}

ProgressBar::ProgressBar(int every_percent, bool terminal)
    : terminal_(terminal),
      every_percent_(every_percent),
      start_(std::chrono::steady_clock::now()) {}

double ProgressBar::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressBar::Stage(const std::string& name, int total) {
  if (open_) Finish();
  stage_ = name;
  total_ = total;
  done_ = 0;
  note_.clear();
  last_bucket_ = -1;
  start_ = std::chrono::steady_clock::now();
  open_ = true;
  if (terminal_) {
    std::fprintf(stderr, "\r%s\033[K", Line(0, "").c_str());
  } else {
    std::fprintf(stderr, "%s: started (%d)\n", stage_.c_str(), total_);
  }
  std::fflush(stderr);
}

std::string ProgressBar::Line(int done, const std::string& note) const {
  const double fraction = total_ > 0 ? static_cast<double>(done) / total_ : 1.0;
  const double seconds = elapsed();
  const double eta = done > 0 ? seconds / done * (total_ - done) : NAN;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '=');
  if (filled < kWidth) bar += '>' + std::string(static_cast<std::size_t>(kWidth - filled - 1), ' ');
  char line[512];
  std::snprintf(line, sizeof line, "%s [%s] %d/%d %3.0f%% elapsed %s ETA %s%s%s", stage_.c_str(),
                bar.c_str(), done, total_, 100 * fraction, FormatDuration(seconds).c_str(),
                FormatDuration(eta).c_str(), note.empty() ? "" : " ", note.c_str());
  return line;
}

void ProgressBar::Update(int done, const std::string& note) {
  if (!open_) return;
  done_ = done;
  note_ = note;
  if (terminal_) {
    std::fprintf(stderr, "\r%s\033[K", Line(done, note).c_str());
  } else if (every_percent_ > 0 && total_ > 0) {
    const int bucket = done * 100 / total_ / every_percent_;
    if (bucket != last_bucket_ && done < total_) {
      std::fprintf(stderr, "%s\n", Line(done, note).c_str());
      last_bucket_ = bucket;
    }
  }
  std::fflush(stderr);
}

void ProgressBar::Finish(const std::string& note) {
  if (!open_) return;
  open_ = false;
  if (terminal_) {
    std::fprintf(stderr, "\r%s\033[K\n", Line(total_, note).c_str());
  } else {
    std::fprintf(stderr, "%s: done in %s%s%s\n", stage_.c_str(), FormatDuration(elapsed()).c_str(),
                 note.empty() ? "" : ", ", note.c_str());
  }
  std::fflush(stderr);
}

void ProgressBar::Print(const std::string& line) {
  if (terminal_ && open_) std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
  if (terminal_ && open_) std::fprintf(stderr, "%s", Line(done_, note_).c_str());
  std::fflush(stderr);
}

}  // namespace marlo::apps
