#include "diagrams/hardware_diagram.h"

#include <stdexcept>

#include "diagrams/controller_loop.h"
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
  // The controller's connections are the simulation's (controller_loop.h).
  const ControllerLoop loop =
      AddControllerLoop(builder, config.controller, config.speed_profile, config.log_period,
                        nullptr, hardware->sensors_output(), hardware->motor_torque_input());
  builder.ExportOutput(hardware->hardware_status_output(), "hardware_status");

  hw.hardware = hardware;
  hw.controller = loop.controller;
  hw.log = loop.log;
  hw.diagram = builder.Build();
  return hw;
}

}  // namespace marlo::diagrams
