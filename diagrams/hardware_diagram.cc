#include "diagrams/hardware_diagram.h"

#include <stdexcept>

#include "diagrams/operator_command_source.h"
#include "diagrams/walking_log_vector.h"
#include "systems/framework/diagram_builder.h"

namespace marlo::diagrams {

HardwareDiagram MakeHardwareDiagram(const HardwareDiagramConfig& config) {
  using namespace systems;
  if (config.speed_profile.empty()) {
    throw std::invalid_argument("HardwareDiagramConfig: speed_profile needs at least one segment");
  }
  if (config.hardware.period != config.controller.period) {
    throw std::invalid_argument(
        "HardwareDiagramConfig: hardware.period (" + std::to_string(config.hardware.period) +
        " s) must equal controller.period (" + std::to_string(config.controller.period) +
        " s): one command per control tick");
  }
  HardwareDiagram hw;
  DiagramBuilder builder("hardware_diagram");
  auto* hardware = builder.AddSystem<MarloHardwareIo>(config.hardware);
  auto* controller = builder.AddSystem(MakeWalkingController(config.controller));
  auto* operator_source = builder.AddSystem<OperatorCommandSource>(config.speed_profile);
  auto* row = builder.AddSystem<WalkingLogVector>(nullptr, 0.35);
  auto* log = builder.AddSystem<VectorLogSink>("log", static_cast<int>(WalkingLogColumns().size()),
                                               config.log_period, WalkingLogColumns());

  // The controller's connections are the simulation's (walking_simulation.cc).
  builder.Connect(hardware->sensors_output(), controller->GetInputPort("sensors"));
  builder.Connect(operator_source->get_output_port(0), controller->GetInputPort("command"));
  builder.Connect(controller->GetOutputPort("motor_torque"), hardware->motor_torque_input());
  builder.Connect(controller->GetOutputPort("control_state"), row->GetInputPort("control_state"));
  builder.Connect(controller->GetOutputPort("motor_torque"), row->GetInputPort("motor_torque"));
  builder.Connect(operator_source->get_output_port(0), row->GetInputPort("command"));
  builder.Connect(row->get_output_port(0), log->get_input_port(0));
  builder.ExportOutput(hardware->hardware_status_output(), "hardware_status");
  builder.ExportOutput(controller->GetOutputPort("supervisor_status"), "supervisor_status");

  hw.hardware = hardware;
  hw.controller = controller;
  hw.log = log;
  hw.diagram = builder.Build();
  return hw;
}

}  // namespace marlo::diagrams
