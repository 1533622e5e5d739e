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
//
// The policy's step-start features (stance-leg angle and rate) are defined
// on the rigid model, just after its plastic impact. On the compliant robot
// the impact takes several milliseconds: at detection the stance-leg rate is
// still about -1.2 rad/s where the rigid impact gives +0.4 (measured at
// 0.5 m/s), and it settles near +0.8. Given the rigid model, the estimator
// therefore takes the measured state `pre_impact_ticks` before the
// detection (before the foot loaded) through the rigid impact map, so the
// features mean what they meant in the gait library.

#include <array>
#include <limits>
#include <memory>

#include "systems/estimators/control_state.h"
#include "systems/framework/leaf_system.h"

namespace marlo::plants {
class PlanarRigidModel;
}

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
  // With an impact model: the measured state this many ticks before the
  // touchdown detection is the pre-impact state (at most kMaxPreImpactTicks).
  int pre_impact_ticks = 4;
};

inline constexpr int kMaxPreImpactTicks = 15;

class StateEstimator final : public LeafSystem {
 public:
  // impact_model: the rigid model whose impact map gives the step-start
  // features (null: the measured state at detection).
  explicit StateEstimator(const StateEstimatorConfig& config = {}, std::string name = "estimator",
                          std::shared_ptr<const plants::PlanarRigidModel> impact_model = nullptr);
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
    double yaw_origin = 0;        // rad, the IMU's yaw at the first message (the heading's 0)
    // The last states (q, dq), newest at `history_head`, `history_size` valid.
    std::array<PlanarCoordinates, kMaxPreImpactTicks + 1> history_q{}, history_dq{};
    int history_head = 0, history_size = 0;
  };
  void Update(const Context& context, State* next) const;
  void CalcControlState(const Context& context, ControlState* out) const;

  StateEstimatorConfig config_;
  std::shared_ptr<const plants::PlanarRigidModel> impact_model_;
};

}  // namespace marlo::systems
