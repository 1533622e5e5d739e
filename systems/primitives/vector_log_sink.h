#pragma once
#include <Eigen/Core>
#include <filesystem>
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
class VectorLogSink final : public LeafSystem {
 public:
  VectorLogSink(std::string name, int size, double period,
                std::vector<std::string> column_names = {});

  const VectorLog& GetLog(const Context& context) const;
  void Clear(const Context& context) const;
  // Writes "time,<column names>" and one row per sample, atomically.
  void WriteCsv(const Context& context, const std::filesystem::path& path) const;
  const std::vector<std::string>& column_names() const { return column_names_; }

 private:
  void Record(const Context& context) const;
  std::vector<std::string> column_names_;
  int log_index_ = -1;
};

}  // namespace marlo::systems
