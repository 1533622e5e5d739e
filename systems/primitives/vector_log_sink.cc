#include "systems/primitives/vector_log_sink.h"

#include <cstdio>
#include <stdexcept>

#include "systems/framework/atomic_file.h"

namespace marlo::systems {

VectorLogSink::VectorLogSink(std::string name, int size, double period,
                             std::vector<std::string> column_names)
    : LeafSystem(std::move(name)), column_names_(std::move(column_names)) {
  if (column_names_.empty()) {
    for (int i = 0; i < size; ++i) column_names_.push_back("u" + std::to_string(i));
  }
  if (static_cast<int>(column_names_.size()) != size) {
    throw std::invalid_argument("VectorLogSink '" + get_name() +
                                "': " + std::to_string(column_names_.size()) +
                                " column names for a vector of size " + std::to_string(size));
  }
  DeclareVectorInputPort("u", size, {column_names_, false});
  log_index_ = DeclareScratch(VectorLog{});
  stream_index_ = DeclareScratch(Stream{});
  if (period > 0) {
    DeclarePeriodicPublishEvent(period, 0, Bind(&VectorLogSink::Record));
  } else if (period == 0) {
    DeclarePerStepPublishEvent(Bind(&VectorLogSink::Record));
    DeclareInitializationPublishEvent(Bind(&VectorLogSink::Record));
  } else {
    throw std::invalid_argument("VectorLogSink '" + get_name() +
                                "': period must be >= 0 (0 = every step), got " +
                                std::to_string(period));
  }
}

void VectorLogSink::Record(const Context& context) const {
  VectorLog& log = context.get_scratch<VectorLog>(log_index_);
  // Per-step publishing can revisit an instant (initialization, then the
  // first step's publish); keep one sample per instant.
  if (!log.times.empty() && log.times.back() == context.get_time()) {
    log.values.back() = get_input_port(0).Eval(context);
    return;
  }
  const Stream& stream = context.get_scratch<Stream>(stream_index_);
  if (stream.observer && !log.times.empty()) {
    stream.observer(log.times.back(), log.values.back());
    if (!stream.keep_samples) {
      log.times.clear();
      log.values.clear();
    }
  }
  log.times.push_back(context.get_time());
  log.values.push_back(get_input_port(0).Eval(context));
}

void VectorLogSink::StreamSamples(const Context& context, SampleObserver observer,
                                  bool keep_samples) const {
  ValidateContext(context);
  context.get_scratch<Stream>(stream_index_) = Stream{std::move(observer), keep_samples};
}

void VectorLogSink::FinishStream(const Context& context) const {
  ValidateContext(context);
  Stream& stream = context.get_scratch<Stream>(stream_index_);
  const VectorLog& log = context.get_scratch<VectorLog>(log_index_);
  if (stream.observer && !log.times.empty()) stream.observer(log.times.back(), log.values.back());
  stream = Stream{};
}

const VectorLog& VectorLogSink::GetLog(const Context& context) const {
  ValidateContext(context);
  return context.get_scratch<VectorLog>(log_index_);
}

void VectorLogSink::Clear(const Context& context) const {
  ValidateContext(context);
  context.get_scratch<VectorLog>(log_index_) = VectorLog{};
}

void VectorLogSink::WriteCsv(const Context& context, const std::filesystem::path& path) const {
  const VectorLog& log = GetLog(context);
  std::string text = "time";
  for (const std::string& name : column_names_) text += "," + name;
  text += "\n";
  char buffer[32];
  for (std::size_t i = 0; i < log.size(); ++i) {
    std::snprintf(buffer, sizeof(buffer), "%.9g", log.times[i]);
    text += buffer;
    for (Eigen::Index j = 0; j < log.values[i].size(); ++j) {
      std::snprintf(buffer, sizeof(buffer), ",%.9g", log.values[i][j]);
      text += buffer;
    }
    text += "\n";
  }
  WriteFileAtomically(path, text);
}

}  // namespace marlo::systems
