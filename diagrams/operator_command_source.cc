#include "diagrams/operator_command_source.h"

#include <cmath>
#include <stdexcept>

#include "diagrams/speed_profile.h"

namespace marlo::diagrams {

OperatorCommandSource::OperatorCommandSource(const std::vector<SpeedSegment>& profile,
                                             std::string name)
    : LeafSystem(std::move(name)) {
  if (profile.empty()) {
    throw std::invalid_argument("OperatorCommandSource: the speed profile has no segment");
  }
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (!std::isfinite(profile[i].start) || !std::isfinite(profile[i].speed) ||
        !std::isfinite(profile[i].heading) ||
        (i > 0 && !(profile[i].start > profile[i - 1].start))) {
      throw std::invalid_argument(
          "OperatorCommandSource: speed_profile[" + std::to_string(i) +
          "] must have a finite speed and heading and a start after the previous one");
    }
    starts_.push_back(profile[i].start);
    speeds_.push_back(profile[i].speed);
    headings_.push_back(profile[i].heading);
  }
  DeclareAbstractOutputPort<systems::OperatorCommand>(
      "command", systems::OperatorCommand{},
      [this](const systems::Context& context, systems::OperatorCommand* out) {
        const std::size_t i = SegmentAt(context.get_time());
        out->target_speed = speeds_[i];
        out->target_heading = headings_[i];
        out->stop = false;
      },
      systems::DirectFeedthrough::None());
}

OperatorCommandSource::OperatorCommandSource(std::function<systems::OperatorCommand(double)> live,
                                             std::string name)
    : LeafSystem(std::move(name)), live_(std::move(live)) {
  if (!live_) throw std::invalid_argument("OperatorCommandSource: the live operator is empty");
  DeclareAbstractOutputPort<systems::OperatorCommand>(
      "command", systems::OperatorCommand{},
      [this](const systems::Context& context, systems::OperatorCommand* out) {
        *out = live_(context.get_time());
      },
      systems::DirectFeedthrough::None());
}

std::size_t OperatorCommandSource::SegmentAt(double t) const {
  std::size_t i = 0;
  while (i + 1 < starts_.size() && t >= starts_[i + 1]) ++i;
  return i;
}

double OperatorCommandSource::SpeedAt(double t) const {
  return live_ ? live_(t).target_speed : speeds_[SegmentAt(t)];
}

double OperatorCommandSource::HeadingAt(double t) const {
  return live_ ? live_(t).target_heading : headings_[SegmentAt(t)];
}

}  // namespace marlo::diagrams
