#pragma once
// StateEstimator: from the robot's sensor message only (encoders, IMU, leg
// force estimates; never ground truth) to the control state.
//
//                    +----------------+
//  sensors --------> | StateEstimator | ---> control_state (ControlState)
//  (MarloSensorMsg)  |  (period h)    |
//                    +----------------+
//
// A discrete block: each tick it reads the latest message and updates its
// estimate; the output is the estimate of the last tick (no direct
// feedthrough, one tick behind the sensors as on the robot).
// Touchdown: the swing leg's force estimate above `touchdown_force` for
// `touchdown_samples` consecutive ticks, once the step is at least
// `min_step_fraction` x T old; then stance and swing swap.

#include <limits>

#include "systems/estimators/control_state.h"
#include "systems/framework/leaf_system.h"

namespace marlo::systems {

struct StateEstimatorConfig {
  double period = 1e-3;            // s
  double step_duration = 0.35;     // s, T of the gaits
  double touchdown_force = 150;    // N
  int touchdown_samples = 2;       // consecutive ticks above the threshold
  double min_step_fraction = 0.5;  // of T before a touchdown may be detected
  // Past T the swing foot is expected down: a lighter load counts.
  double late_touchdown_force = 40;  // N
  // Leg geometry: foot = hip + upper e(qB) + lower e(qA); both 0.5 m on MARLO.
  double upper_segment = 0.5;  // m
  double lower_segment = 0.5;  // m
  // Ticks without a new sequence number after which the data is stale.
  int stale_after_ticks = 20;
  // The speed of the walk the robot starts in, if known (a simulation that
  // starts on a periodic gait's state): the first step's previous-step speed.
  // NaN: unknown until the first step is measured.
  double initial_step_speed = std::numeric_limits<double>::quiet_NaN();
};

class StateEstimator final : public LeafSystem {
 public:
  explicit StateEstimator(const StateEstimatorConfig& config = {}, std::string name = "estimator");
  const StateEstimatorConfig& config() const { return config_; }

  // Sagittal foot position relative to the hip axis for leg angle qLA, knee
  // angle qKA and torso pitch theta (all about +y).
  Eigen::Vector2d FootRelativeToHip(double theta, double leg_angle, double knee_angle) const;

 private:
  struct Memory {
    ControlState state;
    int touchdown_count = 0;
    int stale_ticks = 0;
    bool seen_message = false;
    std::uint64_t last_sequence = 0;
    double step_start_hip_x = 0;  // hip x relative to the stance foot at step start
  };
  void Update(const Context& context, State* next) const;
  void CalcControlState(const Context& context, ControlState* out) const;

  StateEstimatorConfig config_;
};

}  // namespace marlo::systems
