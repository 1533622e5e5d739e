#pragma once
// The walking controller diagram: the same diagram runs against the MARLO
// plant (diagrams/walking_simulation.h) and against the robot's hardware I/O
// block.
//
//                      +------------------------------------------------+
//   sensors ---------->| StateEstimator -> TerrainEstimator             |
//   (MarloSensorMsg)   |       |                |                        |
//                      |       v                v                        |--> motor_torque [6]
//   command ---------->| GaitSupervisor <- GaitPolicy                    |    (motor side, N m)
//   (OperatorCommand)  |       |                                         |--> status
//                      |       v                                         |    (ControllerStatus)
//                      | HzdTracker (+ LateralFootPlacement in 3D)       |
//                      +------------------------------------------------+

#include <filesystem>
#include <limits>
#include <memory>
#include <string>

#include "gait/bezier.h"
#include "systems/controllers/lateral_foot_placement.h"
#include "systems/framework/diagram.h"

namespace marlo::diagrams {

struct WalkingControllerConfig {
  std::filesystem::path urdf;    // the robot model (the tracker's rigid model)
  std::filesystem::path policy;  // a gait library or a learned policy file
  // Optional (empty: none): chooses the step's alpha where `policy`'s features
  // are outside its trained range (systems/policy/gait_policy.h).
  std::filesystem::path fallback_policy;
  double period = 1e-3;  // s, the control rate
  // s, T of the policy's gaits: the one value every block of the diagram
  // (estimator, supervisor, tracker, lateral foot placement) and the log's
  // phase take.
  double step_duration = gait::kStepDuration;
  // The speed of the walk the controller starts in, if known (StateEstimator):
  // a simulation starts on a periodic gait. NaN: unknown (the robot).
  double initial_step_speed = std::numeric_limits<double>::quiet_NaN();
  bool planar = true;  // planar: hips held at zero; 3D adds foot placement
  // GaitPolicy: the speed feature moves this fraction from the last step's
  // speed towards the command (systems/policy/gait_policy.h).
  double speed_regulation_gain = 1.0;
  // ... by at most this much per step (m/s) when that speeds the walk up, and
  // at most max_slowdown otherwise (docs/walking-controller.md).
  double max_speedup = 0.25;
  double max_slowdown = 0.5;
  // GaitSupervisor: step-to-step sagittal foot placement, rad of swing-leg
  // angle per m/s of last-step speed error (gait_supervisor.h).
  double step_foot_placement_gain = 0.0;
  // HzdTracker: within-step foot placement on the hip velocity (hzd_tracker.h),
  // rad per m/s, for every policy: a transition policy that sees the
  // step-start state also recovers in fewer steps with it
  // (docs/walking-controller.md).
  double foot_placement_gain = 0.6;
  double foot_placement_max_offset = 0.3;  // rad, the correction's bound
  // HzdTracker, 3D only: heading feedback through the sagittal foot
  // placement (hzd_tracker.h), rad of swing-leg angle per rad of heading
  // error, within +-heading_max_offset rad; 0 is the paper's controller
  // (no heading control). The planar controller has none.
  double heading_gain = 0.5;
  double heading_max_offset = 0.1;
  double heading_speed_gate = 0.5;  // m/s
  // HzdTracker: the swing knee opens at this rate past T until touchdown (rad/s).
  double swing_extension_rate = 4.0;
  // ... and the swing leg turns backward at this rate past T (rad/s), by at
  // most swing_retraction_max (rad).
  double swing_retraction_rate = 2.0;
  double swing_retraction_max = 0.2;
  // 3D only: the hip abduction control (systems/controllers/lateral_foot_placement.h);
  // the planar controller holds the hips at zero instead. Its step_duration
  // is this config's.
  systems::LateralFootPlacementConfig lateral;
};

// Builds the controller; throws naming the file or field on bad input.
std::unique_ptr<systems::Diagram> MakeWalkingController(const WalkingControllerConfig& config);

}  // namespace marlo::diagrams
