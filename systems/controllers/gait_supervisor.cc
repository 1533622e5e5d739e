#include "systems/controllers/gait_supervisor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gait/bezier.h"

namespace marlo::systems {

GaitSupervisor::GaitSupervisor(const GaitSupervisorConfig& config, std::string name)
    : LeafSystem(std::move(name)), config_(config) {
  if (!(config.period > 0) || !(config.step_duration > 0) || !(config.max_tilt > 0)) {
    throw std::invalid_argument("GaitSupervisor '" + get_name() +
                                "': period, step duration and max tilt must be positive");
  }
  DeclareAbstractInputPort<ControlState>("control_state");
  DeclareAbstractInputPort<OperatorCommand>("command");
  DeclareVectorInputPort("alpha", gait::kAlphaSize);
  DeclareAbstractInputPort<PolicyStatus>("policy_status", /*optional=*/true);
  DeclareAbstractState(Memory{});
  // One decision per state, memoized; both outputs and the update read it.
  DeclareAbstractOutputPort<Memory>(
      "decision", Memory{},
      [this](const Context& context, Memory* out) { *out = Decide(context); });
  DeclareAbstractOutputPort<TrackerCommand>(
      "tracker_command", TrackerCommand{}, [this](const Context& context, TrackerCommand* out) {
        *out = GetOutputPort("decision").Eval<Memory>(context).command;
      });
  DeclareAbstractOutputPort<SupervisorStatus>(
      "supervisor_status", SupervisorStatus{},
      [this](const Context& context, SupervisorStatus* out) {
        *out = GetOutputPort("decision").Eval<Memory>(context).status;
      });
  DeclarePeriodicUnrestrictedUpdateEvent(config.period, 0, Bind(&GaitSupervisor::Update));
}

Eigen::Matrix<double, 30, 1> GaitSupervisor::Rebase(const Eigen::Matrix<double, 30, 1>& alpha,
                                                    const ControlState& state,
                                                    double target_speed) const {
  Eigen::Matrix<double, 30, 1> rebased = alpha;
  const double offset =
      std::clamp(-config_.foot_placement_gain * (state.previous_step_speed - target_speed),
                 -config_.foot_placement_max_offset, config_.foot_placement_max_offset);
  if (state.step_index > 0) {
    rebased[gait::AlphaIndex(gait::kSwingLegAngle, 4)] += offset;
    rebased[gait::AlphaIndex(gait::kSwingLegAngle, 5)] += offset;
  }
  for (int joint = 0; joint < gait::kJointCount; ++joint) {
    if (joint == config_.free_joint) continue;
    const double q = state.q[joint];
    const double rate =
        config_.rebase_velocity
            ? state.dq[joint]
            : gait::kBezierDegree *
                  (alpha[gait::AlphaIndex(joint, 1)] - alpha[gait::AlphaIndex(joint, 0)]) /
                  config_.step_duration;
    rebased[gait::AlphaIndex(joint, 0)] = q;
    rebased[gait::AlphaIndex(joint, 1)] = q + rate * config_.step_duration / gait::kBezierDegree;
  }
  return rebased;
}

void GaitSupervisor::Update(const Context& context, State* next) const {
  next->get_mutable_abstract_state<Memory>(0) = GetOutputPort("decision").Eval<Memory>(context);
}

GaitSupervisor::Memory GaitSupervisor::Decide(const Context& context) const {
  const ControlState& state = GetInputPort("control_state").Eval<ControlState>(context);
  const OperatorCommand& command = GetInputPort("command").Eval<OperatorCommand>(context);
  Memory memory = context.get_abstract_state<Memory>(0);
  SupervisorStatus& status = memory.status;
  TrackerCommand& tracker = memory.command;

  auto safe = [&](const std::string& reason) {
    tracker.mode = ControllerMode::kDamping;
    status.mode = ControllerMode::kDamping;
    status.reason = reason;
  };
  if (status.fell) {
    safe(status.reason);
  } else if (!state.valid) {
    safe(state.fault.empty() ? "no sensor data yet" : state.fault);
  } else if (std::abs(state.q[0]) > config_.max_tilt ||
             std::abs(state.torso_roll) > config_.max_tilt ||
             -state.stance_foot.y() < config_.min_hip_height) {
    status.fell = true;
    safe("fall: torso pitch " + std::to_string(state.q[0]) + " rad, roll " +
         std::to_string(state.torso_roll) + " rad, hip height " +
         std::to_string(-state.stance_foot.y()) + " m");
  } else if (command.stop) {
    safe("operator stop");
  } else {
    const bool new_step =
        tracker.mode != ControllerMode::kWalk || state.step_index != tracker.step_index;
    if (new_step) {
      const Eigen::VectorXd& alpha = GetInputPort("alpha").Eval(context);
      tracker.alpha = Rebase(alpha, state, command.target_speed);
      tracker.step_index = state.step_index;
      const InputPort& policy_port = GetInputPort("policy_status");
      if (policy_port.HasValue(context)) {
        const PolicyStatus& policy = policy_port.Eval<PolicyStatus>(context);
        status.policy_clamped = policy.clamped;
        status.policy_fallback = policy.fallback;
      }
    }
    tracker.heading = command.target_heading;
    tracker.mode = ControllerMode::kWalk;
    status.mode = ControllerMode::kWalk;
    status.reason.clear();
  }
  status.step_index = tracker.step_index;
  return memory;
}

}  // namespace marlo::systems
