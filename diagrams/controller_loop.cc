#include "diagrams/controller_loop.h"

#include "diagrams/operator_command_source.h"
#include "diagrams/walking_log_vector.h"

namespace marlo::diagrams {

ControllerLoop AddControllerLoop(systems::DiagramBuilder& builder,
                                 const WalkingControllerConfig& controller,
                                 const std::vector<SpeedSegment>& speed_profile, double log_period,
                                 std::shared_ptr<const plants::Terrain> terrain,
                                 const systems::OutputPort& sensors,
                                 const systems::InputPort& motor_torque,
                                 std::function<systems::OperatorCommand(double)> live_command) {
  ControllerLoop loop;
  loop.controller = builder.AddSystem(MakeWalkingController(controller));
  loop.operator_source = live_command
                             ? builder.AddSystem<OperatorCommandSource>(std::move(live_command))
                             : builder.AddSystem<OperatorCommandSource>(speed_profile);
  loop.log_row = builder.AddSystem<WalkingLogVector>(std::move(terrain), controller.step_duration);
  loop.log = builder.AddSystem<systems::VectorLogSink>(
      "log", static_cast<int>(WalkingLogColumns().size()), log_period, WalkingLogColumns());

  const auto& command = loop.operator_source->get_output_port(0);
  const auto& torque = loop.controller->GetOutputPort("motor_torque");
  builder.Connect(sensors, loop.controller->GetInputPort("sensors"));
  builder.Connect(sensors, loop.log_row->GetInputPort("sensors"));
  builder.Connect(command, loop.controller->GetInputPort("command"));
  builder.Connect(torque, motor_torque);
  builder.Connect(loop.controller->GetOutputPort("control_state"),
                  loop.log_row->GetInputPort("control_state"));
  builder.Connect(torque, loop.log_row->GetInputPort("motor_torque"));
  builder.Connect(command, loop.log_row->GetInputPort("command"));
  builder.Connect(loop.controller->GetOutputPort("supervisor_status"),
                  loop.log_row->GetInputPort("supervisor_status"));
  builder.Connect(loop.log_row->get_output_port(0), loop.log->get_input_port(0));
  builder.ExportOutput(loop.controller->GetOutputPort("supervisor_status"), "supervisor_status");
  return loop;
}

}  // namespace marlo::diagrams
