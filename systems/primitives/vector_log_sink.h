#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "systems/framework/leaf_system.h"

namespace marlo::systems {

// The samples a VectorLogSink recorded in one context.
struct VectorLog {
  std::vector<double> times;
  std::vector<Eigen::VectorXd> values;
  std::size_t size() const { return times.size(); }
};

//        +---------------+
//  u --> | VectorLogSink |   records (t, u) at each publish
//        +---------------+
// Publishes periodically (period > 0) or at every simulator step (period 0).
// The log lives in the context, so one diagram can serve several runs.
// A run of any length can stream its samples instead (StreamSamples): each
// is handed on once final and the log keeps only the last, so memory stays
// bounded whatever the duration.
class VectorLogSink final : public LeafSystem {
 public:
  VectorLogSink(std::string name, int size, double period,
                std::vector<std::string> column_names = {});

  const VectorLog& GetLog(const Context& context) const;
  void Clear(const Context& context) const;
  // Writes "time,<column names>" and one row per sample, atomically.
  void WriteCsv(const Context& context, const std::filesystem::path& path) const;
  const std::vector<std::string>& column_names() const { return column_names_; }

  // Called with each sample once it is final: per-step publishing can
  // revisit an instant, so a sample is final when the next instant's arrives
  // or at FinishStream.
  using SampleObserver = std::function<void(double time, const Eigen::VectorXd& value)>;
  // From now on hands each final sample of `context` to `observer`; with
  // keep_samples false the log holds only the last (not yet final) sample.
  void StreamSamples(const Context& context, SampleObserver observer, bool keep_samples) const;
  // Hands on the last sample and ends the stream (the observer is dropped).
  void FinishStream(const Context& context) const;

 private:
  struct Stream {
    SampleObserver observer;  // empty: not streaming
    bool keep_samples = true;
  };
  void Record(const Context& context) const;
  std::vector<std::string> column_names_;
  int log_index_ = -1;
  int stream_index_ = -1;
};

}  // namespace marlo::systems
