#pragma once
// WalkingLogVector: gathers one row of the walking log from the plant's
// ground truth, the controller's estimate and torques, the operator command,
// the push and the terrain under the torso (a terrain-aware logger: the
// column terrain_under_torso lets a plot show the ground). Its output feeds
// a VectorLogSink whose columns are WalkingLogColumns().
//
//   ground_truth (MarloGroundTruth) --> +------------------+
//   control_state (ControlState) -----> |                  |
//   motor_torque [6] -----------------> | WalkingLogVector | --> row [WalkingLogColumns().size()]
//   command (OperatorCommand) --------> |                  |
//   push [3] -------------------------> |                  |
//   supervisor_status ----------------> +------------------+
//
// ground_truth and push are optional: the hardware diagram has neither (the
// robot's pose is not measured, pushes are not known). Without ground truth
// the base pose, v_hip and terrain_under_torso are NaN and q_/dq_ are the
// encoder angles and rates of the controller's estimate; without push, 0.
// supervisor_status (SupervisorStatus, optional; without it NaN) gives
// policy_clamped (1: a feature of the step was outside the policy's trained
// range) and policy_fallback (1: the fallback policy chose the step's gait),
// as the supervisor latched them with the step's alpha. heading_cmd is the
// operator's target heading and yaw the estimator's torso yaw (rad).

#include <memory>

#include "plants/terrain/terrain.h"
#include "systems/framework/leaf_system.h"

namespace marlo::diagrams {

class WalkingLogVector final : public systems::LeafSystem {
 public:
  WalkingLogVector(std::shared_ptr<const plants::Terrain> terrain, double step_duration,
                   std::string name = "log_row");

 private:
  void CalcRow(const systems::Context& context, Eigen::VectorXd* row) const;
  std::shared_ptr<const plants::Terrain> terrain_;
  double step_duration_;
};

}  // namespace marlo::diagrams
