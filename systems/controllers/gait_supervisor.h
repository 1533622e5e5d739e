#pragma once
// GaitSupervisor: step bookkeeping, the operator's command and safety.
//
//                     +----------------+
//  control_state ---> |                | ---> tracker_command (TrackerCommand)
//  command ---------> | GaitSupervisor | ---> supervisor_status (SupervisorStatus)
//  alpha [30] ------> |   (period h)   |
//  policy_status ---> |                |
//  (optional)         +----------------+
//
// At the first valid estimate and at every touchdown (a new step index from
// the estimator) it latches the policy's alpha for the new step and re-bases
// it: the first two Bezier coefficients of the four actuated outputs are set
// so that the desired trajectory starts at the measured post-impact position
// (and rate), so the output error starts at zero and the gait's end is kept.
// The outputs show the decision of the present tick (direct feedthrough from
// the inputs), so the tracker switches to the new step's alpha at the same
// tick the estimator reports the touchdown. With the policy's status
// connected, the status says whether the step's gait came from clamped
// features or the fallback policy (read only at a step's start, as alpha).
// Operator stop, an invalid estimate (NaN, stale data) or a fall switch to
// the safe mode (joint damping); a fall latches.
// Fall: |torso pitch| or |roll| above max_tilt, or the hip lower than
// min_hip_height above the stance foot.

#include <string>

#include "systems/controllers/tracker_command.h"
#include "systems/estimators/control_state.h"
#include "systems/framework/leaf_system.h"
#include "systems/policy/policy_status.h"

namespace marlo::systems {

struct SupervisorStatus {
  ControllerMode mode = ControllerMode::kDamping;
  bool fell = false;
  std::string reason;  // why not walking
  long step_index = -1;
  // Of the policy's decision for step_index (policy_status, when connected).
  bool policy_clamped = false;
  bool policy_fallback = false;
};

struct GaitSupervisorConfig {
  double period = 1e-3;
  double step_duration = 0.35;
  double max_tilt = 0.9;         // rad
  double min_hip_height = 0.45;  // m
  bool rebase_velocity = true;
  int free_joint = 1;  // the coordinate the tracker leaves free (not re-based)
  // Sagittal foot placement: at each step the swing leg's final angle moves
  // by -gain x (v_prev - v_cmd) rad (a faster-than-commanded robot reaches
  // further forward and slows down), clamped to +-max_offset.
  double foot_placement_gain = 0.0;         // rad per m/s
  double foot_placement_max_offset = 0.15;  // rad
};

class GaitSupervisor final : public LeafSystem {
 public:
  explicit GaitSupervisor(const GaitSupervisorConfig& config = {}, std::string name = "supervisor");
  const GaitSupervisorConfig& config() const { return config_; }

  // The re-based alpha for a step starting at `state` (exposed for tests).
  Eigen::Matrix<double, 30, 1> Rebase(const Eigen::Matrix<double, 30, 1>& alpha,
                                      const ControlState& state, double target_speed) const;

 private:
  struct Memory {
    TrackerCommand command;
    SupervisorStatus status;
  };
  Memory Decide(const Context& context) const;
  void Update(const Context& context, State* next) const;
  GaitSupervisorConfig config_;
};

}  // namespace marlo::systems
