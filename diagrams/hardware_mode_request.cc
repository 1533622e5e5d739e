#include "diagrams/hardware_mode_request.h"

#include "systems/controllers/gait_supervisor.h"

namespace marlo::diagrams {

HardwareModeRequest::HardwareModeRequest(std::function<systems::CommandRequest()> operator_request,
                                         std::string name)
    : LeafSystem(std::move(name)), operator_request_(std::move(operator_request)) {
  DeclareAbstractInputPort<systems::SupervisorStatus>("supervisor_status");
  DeclareAbstractOutputPort<systems::CommandRequest>(
      "mode_request", systems::CommandRequest{},
      [this](const systems::Context& context, systems::CommandRequest* out) {
        const auto& supervisor = get_input_port(0).Eval<systems::SupervisorStatus>(context);
        *out = {};
        if (operator_request_) {
          *out = operator_request_();
          if (out->mode != systems::CommandMode::kRun) return;
        }
        if (supervisor.mode != systems::ControllerMode::kWalk) {
          out->mode = systems::CommandMode::kDamping;
          out->kind = "controller_safe_mode";
          out->reason = supervisor.reason.empty() ? "the supervisor is not walking"
                                                  : "supervisor: " + supervisor.reason;
        }
      },
      systems::DirectFeedthrough::All());
}

}  // namespace marlo::diagrams
