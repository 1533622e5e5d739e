#pragma once
// Progress of a long command on stderr. On a terminal one line is redrawn in
// place: [=====>    ] done/total percent, elapsed, ETA (from the rate so
// far), and the caller's note. Elsewhere (a log, CI) a plain line per stage
// when it starts and when it ends, and one every `every_percent` in between
// (0: none).

#include <chrono>
#include <string>

namespace marlo::apps {

// "1m05s", "2h03m"; "--" for a negative or non-finite value.
std::string FormatDuration(double seconds);

class ProgressBar {
 public:
  explicit ProgressBar(int every_percent = 0);
  ProgressBar(int every_percent, bool terminal);  // tests: the output kind fixed
  // A new stage (a name such as "fit speed_nn"): restarts the clock.
  void Stage(const std::string& name, int total);
  void Update(int done, const std::string& note = "");
  // Ends the current stage's line (the ETA then reads the elapsed time).
  void Finish(const std::string& note = "");
  // A line of the command's own output on stdout, printed above the bar.
  void Print(const std::string& line);
  // Seconds since the stage started.
  double elapsed() const;

 private:
  std::string Line(int done, const std::string& note) const;
  bool terminal_;
  int every_percent_;
  std::string stage_;
  int total_ = 0, done_ = 0, last_bucket_ = -1;
  std::string note_;
  bool open_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace marlo::apps
