#include "diagrams/speed_profile.h"

namespace marlo::diagrams {

double CommandedSpeedAt(const std::vector<SpeedSegment>& profile, double t) {
  double speed = profile.empty() ? 0.0 : profile.front().speed;
  for (const SpeedSegment& segment : profile) {
    if (t >= segment.start) speed = segment.speed;
  }
  return speed;
}

}  // namespace marlo::diagrams
