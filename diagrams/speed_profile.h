#pragma once
// The operator's commanded speed and heading as a scenario gives them: piecewise constant
// over time. Shared by the simulation, the robot program and the scenario
// reader; no simulation code.

#include <vector>

namespace marlo::diagrams {

// The commanded speed is held piecewise constant: `speed` from `start` on.
// The heading likewise (3D; the torso's yaw to hold, 0 where it starts).
struct SpeedSegment {
  double start = 0;    // s
  double speed = 0;    // m/s
  double heading = 0;  // rad
};

// The commanded speed at time t (the segment holding t; before the first
// segment's start, its speed).
double CommandedSpeedAt(const std::vector<SpeedSegment>& profile, double t);

}  // namespace marlo::diagrams
