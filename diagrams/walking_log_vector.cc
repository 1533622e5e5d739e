#include "diagrams/walking_log_vector.h"

#include <limits>

#include "plants/simbody/marlo_multibody.h"
#include "systems/controllers/gait_supervisor.h"
#include "systems/estimators/control_state.h"

namespace marlo::diagrams {

std::vector<std::string> WalkingLogColumns() {
  std::vector<std::string> columns = {"base_x",  "base_y",  "base_z", "base_qw",
                                      "base_qx", "base_qy", "base_qz"};
  for (const char* prefix : {"q_", "dq_", "tau_"}) {
    for (auto name : systems::kMotorNames) columns.push_back(prefix + std::string(name));
  }
  for (const char* name : {"theta", "dtheta", "phase", "stance", "step", "v_cmd", "v_measured",
                           "v_hip", "push_x", "push_y", "push_z", "terrain_under_torso",
                           "policy_clamped", "policy_fallback", "heading_cmd", "yaw"}) {
    columns.push_back(name);
  }
  return columns;
}

WalkingLogVector::WalkingLogVector(std::shared_ptr<const plants::Terrain> terrain,
                                   double step_duration, std::string name)
    : LeafSystem(std::move(name)), terrain_(std::move(terrain)), step_duration_(step_duration) {
  DeclareAbstractInputPort<plants::MarloGroundTruth>("ground_truth", /*optional=*/true);
  DeclareAbstractInputPort<systems::ControlState>("control_state");
  DeclareVectorInputPort("motor_torque", systems::kNumMotors);
  DeclareAbstractInputPort<systems::OperatorCommand>("command");
  DeclareVectorInputPort("push", 3, {{}, /*optional=*/true});
  DeclareAbstractInputPort<systems::SupervisorStatus>("supervisor_status", /*optional=*/true);
  DeclareAbstractInputPort<systems::MarloSensorMessage>("sensors", /*optional=*/true);
  DeclareVectorOutputPort("row", static_cast<int>(WalkingLogColumns().size()),
                          &WalkingLogVector::CalcRow, systems::DirectFeedthrough::All(),
                          WalkingLogColumns());
}

void WalkingLogVector::CalcRow(const systems::Context& context, Eigen::VectorXd* row) const {
  const auto& state = GetInputPort("control_state").Eval<systems::ControlState>(context);
  const Eigen::VectorXd& torque = GetInputPort("motor_torque").Eval(context);
  const auto& command = GetInputPort("command").Eval<systems::OperatorCommand>(context);
  const systems::InputPort& push_port = GetInputPort("push");
  const Eigen::Vector3d push = push_port.HasValue(context)
                                   ? Eigen::Vector3d(push_port.Eval(context))
                                   : Eigen::Vector3d::Zero();
  const systems::InputPort& truth_port = GetInputPort("ground_truth");
  const plants::MarloPose* pose = truth_port.HasValue(context)
                                      ? &truth_port.Eval<plants::MarloGroundTruth>(context).pose
                                      : nullptr;
  // Without ground truth the encoders: as the robot side holds them now
  // (so the t = 0 row has the connect reply's), else the estimate's.
  const systems::InputPort& sensors_port = GetInputPort("sensors");
  const systems::MarloSensorMessage* sensors =
      sensors_port.HasValue(context) ? &sensors_port.Eval<systems::MarloSensorMessage>(context)
                                     : nullptr;
  const auto& encoder_angle = sensors ? sensors->motor_position : state.motor_position;
  const auto& encoder_rate = sensors ? sensors->motor_velocity : state.motor_velocity;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  int i = 0;
  for (int k = 0; k < 3; ++k) (*row)[i++] = pose ? pose->torso_position[k] : nan;
  (*row)[i++] = pose ? pose->torso_orientation.w() : nan;
  (*row)[i++] = pose ? pose->torso_orientation.x() : nan;
  (*row)[i++] = pose ? pose->torso_orientation.y() : nan;
  (*row)[i++] = pose ? pose->torso_orientation.z() : nan;
  for (int m = 0; m < systems::kNumMotors; ++m) {
    (*row)[i++] = pose ? pose->motor_angle[m] : encoder_angle[m];
  }
  for (int m = 0; m < systems::kNumMotors; ++m) {
    (*row)[i++] = pose ? pose->motor_rate[m] : encoder_rate[m];
  }
  for (int m = 0; m < systems::kNumMotors; ++m) (*row)[i++] = torque[m];
  (*row)[i++] = state.q[0];
  (*row)[i++] = state.dq[0];
  (*row)[i++] = std::min(state.time_in_step / step_duration_, 1.0);
  (*row)[i++] = state.stance_leg;
  (*row)[i++] = static_cast<double>(state.step_index);
  (*row)[i++] = command.target_speed;
  (*row)[i++] = state.previous_step_speed;
  (*row)[i++] = pose ? pose->torso_linear_velocity.x() : nan;
  for (int k = 0; k < 3; ++k) (*row)[i++] = push[k];
  (*row)[i++] = pose ? terrain_->Height(pose->torso_position.x(), pose->torso_position.y()) : nan;
  const systems::InputPort& supervisor_port = GetInputPort("supervisor_status");
  const systems::SupervisorStatus* supervisor =
      supervisor_port.HasValue(context) ? &supervisor_port.Eval<systems::SupervisorStatus>(context)
                                        : nullptr;
  (*row)[i++] = supervisor ? static_cast<double>(supervisor->policy_clamped) : nan;
  (*row)[i++] = supervisor ? static_cast<double>(supervisor->policy_fallback) : nan;
  (*row)[i++] = command.target_heading;
  (*row)[i++] = state.torso_yaw;
}

}  // namespace marlo::diagrams
