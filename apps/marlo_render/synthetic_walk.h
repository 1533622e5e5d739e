#pragma once
// A made-up walking motion (torso moving forward with a small bounce, legs
// swinging in antiphase) for `marlo-render --benchmark` when no log is given:
// every frame then moves the robot and the camera, as in a real replay.

#include "render/robot_log.h"

namespace marlo::apps {

render::RobotLog SyntheticWalk(double duration, double speed);

}  // namespace marlo::apps
