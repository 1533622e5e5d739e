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
//   supervisor_status ----------------> |                  |
//   sensors (MarloSensorMessage) -----> +------------------+
//
// ground_truth and push are optional: the hardware diagram has neither (the
// robot's pose is not measured, pushes are not known). Without ground truth
// the base pose, v_hip and terrain_under_torso are NaN and q_/dq_ are the
// encoder angles and rates of `sensors` (optional; without it, of the
// controller's estimate, one tick older); without push, 0.
// supervisor_status (SupervisorStatus, optional; without it NaN) gives
// policy_clamped (1: a feature of the step was outside the policy's trained
// range) and policy_fallback (1: the fallback policy chose the step's gait),
// as the supervisor latched them with the step's alpha. heading_cmd is the
// operator's target heading and yaw the estimator's torso yaw (rad).

#include <memory>
#include <string>
#include <vector>

#include "plants/terrain/terrain.h"
#include "systems/framework/leaf_system.h"

namespace marlo::diagrams {

// The log's columns after "time" (which the log sink adds first), in order
// (the renderer reads the first ones by name): base_x, base_y, base_z, base_qw, base_qx, base_qy,
// base_qz, q_<motor> (6), dq_<motor> (6), tau_<motor> (6, motor side), theta, dtheta, phase, stance
// (0 right, 1 left), step, v_cmd, v_measured (average speed of the last step), v_hip (forward
// velocity of the torso), push_x, push_y, push_z, terrain_under_torso, policy_clamped,
// policy_fallback.
std::vector<std::string> WalkingLogColumns();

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
