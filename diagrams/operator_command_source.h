#pragma once
// OperatorCommandSource: a scripted operator, the commanded speed and
// heading held piecewise constant over time; or a live one (an operator
// console), whose command is read at each evaluation.
//
//   +-----------------------+
//   | OperatorCommandSource | ---> command (OperatorCommand)
//   +-----------------------+

#include <functional>
#include <vector>

#include "systems/framework/leaf_system.h"
#include "systems/messages/marlo_messages.h"

namespace marlo::diagrams {

struct SpeedSegment;

class OperatorCommandSource final : public systems::LeafSystem {
 public:
  // Segments sorted by start; before the first start its speed applies.
  explicit OperatorCommandSource(const std::vector<SpeedSegment>& profile,
                                 std::string name = "operator");
  // The live operator: `live(t)` is the command at time t.
  explicit OperatorCommandSource(std::function<systems::OperatorCommand(double)> live,
                                 std::string name = "operator");
  double SpeedAt(double t) const;
  double HeadingAt(double t) const;

 private:
  std::size_t SegmentAt(double t) const;
  std::vector<double> starts_, speeds_, headings_;
  std::function<systems::OperatorCommand(double)> live_;
};

}  // namespace marlo::diagrams
