#include "gait/gait_record.h"

#include <stdexcept>

namespace marlo::gait {

std::string_view ToString(GaitKind kind) {
  switch (kind) {
    case GaitKind::kPeriodic:
      return "periodic";
    case GaitKind::kTransition:
      return "transition";
    case GaitKind::kPerturbed:
      return "perturbed";
  }
  return "unknown";
}

GaitKind GaitKindFromString(std::string_view text) {
  if (text == "periodic") return GaitKind::kPeriodic;
  if (text == "transition") return GaitKind::kTransition;
  if (text == "perturbed") return GaitKind::kPerturbed;
  throw std::invalid_argument(
      "gait kind: expected one of periodic, transition, perturbed; found '" + std::string(text) +
      "'");
}

WorstMargin Worst(const ConstraintMargins& margins) {
  WorstMargin worst{margins[0], 0};
  for (int i = 1; i < kMarginCount; ++i) {
    if (margins[i] < worst.value) worst = {margins[i], i};
  }
  return worst;
}

}  // namespace marlo::gait
