#include "apps/marlo_render/synthetic_walk.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "systems/messages/marlo_messages.h"

namespace marlo::apps {

render::RobotLog SyntheticWalk(double duration, double speed) {
  constexpr double kStepPeriod = 0.7;  // s per left-right stride (two 0.35 s steps)
  constexpr double kSampleRate = 200;  // Hz, like a logged simulation
  std::vector<render::RobotLogSample> samples;
  const int count = static_cast<int>(duration * kSampleRate) + 1;
  for (int i = 0; i < count; ++i) {
    const double t = i / kSampleRate;
    const double phase = 2 * std::numbers::pi * t / kStepPeriod;
    render::RobotLogSample sample;
    sample.time = t;
    sample.base_position = Eigen::Vector3d(speed * t, 0, 0.92 + 0.015 * std::cos(2 * phase));
    sample.base_orientation =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.05 * std::sin(phase), Eigen::Vector3d::UnitX()));
    // Leg direction swings +-0.3 rad, the knee bends more in swing.
    for (int leg = 0; leg < 2; ++leg) {
      const double s = std::sin(phase + leg * std::numbers::pi);
      const double direction = 0.3 * s;
      const double knee = 0.9 + 0.25 * std::max(0.0, -std::cos(phase + leg * std::numbers::pi));
      const int base = leg == 0 ? systems::kRightMotorA : systems::kLeftMotorA;
      sample.motor_angles[base] = direction - knee / 2;      // motor A
      sample.motor_angles[base + 1] = direction + knee / 2;  // motor B
      sample.motor_angles[base + 2] = 0.02 * s;              // hip abduction
    }
    sample.commanded_speed = speed;
    sample.measured_speed = speed + 0.05 * std::sin(phase);
    samples.push_back(sample);
  }
  return render::RobotLog(std::move(samples));
}

}  // namespace marlo::apps
