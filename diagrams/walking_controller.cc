#include "diagrams/walking_controller.h"

#include <cmath>
#include <stdexcept>

#include "plants/model/marlo_kinematics.h"
#include "plants/model/urdf_loader.h"
#include "plants/rigid/planar_rigid_model.h"
#include "systems/controllers/gait_supervisor.h"
#include "systems/controllers/hzd_tracker.h"
#include "systems/estimators/state_estimator.h"
#include "systems/estimators/terrain_estimator.h"
#include "systems/framework/diagram_builder.h"
#include "systems/policy/gait_policy.h"
#include "systems/primitives/adder.h"

namespace marlo::diagrams {

std::unique_ptr<systems::Diagram> MakeWalkingController(const WalkingControllerConfig& config) {
  using namespace systems;
  if (!(config.period > 0)) {
    throw std::invalid_argument("WalkingControllerConfig: period must be positive, got " +
                                std::to_string(config.period));
  }
  if (!(config.step_duration > 0) || !std::isfinite(config.step_duration)) {
    throw std::invalid_argument(
        "WalkingControllerConfig: step_duration must be positive and finite, got " +
        std::to_string(config.step_duration));
  }
  const plants::RobotDescription robot = plants::LoadRobotDescription(config.urdf);
  const plants::MarloLegGeometry geometry = plants::MarloLegGeometryFrom(robot);
  auto model = std::make_shared<const plants::PlanarRigidModel>(robot);
  auto regressor = LoadGaitPolicy(config.policy);
  auto fallback = config.fallback_policy.empty() ? nullptr : LoadGaitPolicy(config.fallback_policy);

  DiagramBuilder builder("walking_controller");
  StateEstimatorConfig estimator_config;
  estimator_config.period = config.period;
  estimator_config.step_duration = config.step_duration;
  estimator_config.initial_step_speed = config.initial_step_speed;
  estimator_config.upper_segment = geometry.thigh_length;
  estimator_config.lower_segment = geometry.lower_leg_length;
  auto* estimator = builder.AddSystem<StateEstimator>(estimator_config, "estimator", model);
  TerrainEstimatorConfig terrain_config;
  terrain_config.period = config.period;
  auto* terrain = builder.AddSystem<TerrainEstimator>(terrain_config);
  GaitPolicyConfig policy_config;
  policy_config.speed_regulation_gain = config.speed_regulation_gain;
  policy_config.max_speedup = config.max_speedup;
  policy_config.max_slowdown = config.max_slowdown;
  auto* policy = builder.AddSystem<GaitPolicy>(regressor, policy_config, "policy", fallback);
  GaitSupervisorConfig supervisor_config;
  supervisor_config.period = config.period;
  supervisor_config.step_duration = config.step_duration;
  supervisor_config.foot_placement_gain = config.step_foot_placement_gain;
  auto* supervisor = builder.AddSystem<GaitSupervisor>(supervisor_config);
  HzdTrackerConfig tracker_config;
  tracker_config.step_duration = config.step_duration;
  tracker_config.leg_gear_ratio = model->gear_ratio();
  tracker_config.leg_torque_limit = model->motor_torque_limit();
  tracker_config.foot_placement_gain = config.foot_placement_gain;
  tracker_config.foot_placement_max_offset = config.foot_placement_max_offset;
  tracker_config.heading_gain = config.planar ? 0.0 : config.heading_gain;
  tracker_config.heading_max_offset = config.heading_max_offset;
  tracker_config.heading_speed_gate = config.heading_speed_gate;
  tracker_config.swing_extension_rate = config.swing_extension_rate;
  tracker_config.swing_retraction_rate = config.swing_retraction_rate;
  tracker_config.swing_retraction_max = config.swing_retraction_max;
  if (!config.planar) {
    // The lateral block owns the hips while walking (the tracker still
    // damps them in the safe mode).
    tracker_config.hip_kp = 0;
    tracker_config.hip_kd = 0;
  }
  auto* tracker = builder.AddSystem<HzdTracker>(model, tracker_config);

  builder.ExportInput(estimator->GetInputPort("sensors"), "sensors");
  builder.ExportInput(policy->GetInputPort("command"), "command");
  builder.ExportInput(supervisor->GetInputPort("command"), "command");
  builder.Connect(estimator->GetOutputPort("control_state"),
                  terrain->GetInputPort("control_state"));
  builder.Connect(estimator->GetOutputPort("control_state"), policy->GetInputPort("control_state"));
  builder.Connect(terrain->GetOutputPort("terrain"), policy->GetInputPort("terrain"));
  builder.Connect(estimator->GetOutputPort("control_state"),
                  supervisor->GetInputPort("control_state"));
  builder.Connect(policy->GetOutputPort("alpha"), supervisor->GetInputPort("alpha"));
  builder.Connect(policy->GetOutputPort("policy_status"),
                  supervisor->GetInputPort("policy_status"));
  builder.Connect(estimator->GetOutputPort("control_state"),
                  tracker->GetInputPort("control_state"));
  builder.Connect(supervisor->GetOutputPort("tracker_command"),
                  tracker->GetInputPort("tracker_command"));
  if (config.planar) {
    builder.ExportOutput(tracker->GetOutputPort("motor_torque"), "motor_torque");
  } else {
    LateralFootPlacementConfig lateral_config = config.lateral;
    lateral_config.step_duration = config.step_duration;
    auto* lateral = builder.AddSystem<LateralFootPlacement>(lateral_config);
    auto* sum = builder.AddSystem<Adder>("motor_torque_sum", 2, kNumMotors);
    builder.Connect(estimator->GetOutputPort("control_state"),
                    lateral->GetInputPort("control_state"));
    builder.Connect(supervisor->GetOutputPort("tracker_command"),
                    lateral->GetInputPort("tracker_command"));
    builder.Connect(tracker->GetOutputPort("motor_torque"), sum->get_input_port(0));
    builder.Connect(lateral->GetOutputPort("hip_torque"), sum->get_input_port(1));
    builder.ExportOutput(sum->get_output_port(0), "motor_torque");
  }
  builder.ExportOutput(estimator->GetOutputPort("control_state"), "control_state");
  builder.ExportOutput(supervisor->GetOutputPort("supervisor_status"), "supervisor_status");
  builder.ExportOutput(tracker->GetOutputPort("tracking_error"), "tracking_error");
  builder.ExportOutput(policy->GetOutputPort("policy_status"), "policy_status");
  return builder.Build();
}

}  // namespace marlo::diagrams
