#include "diagrams/hardware_diagram.h"

#include <cmath>
#include <stdexcept>

#include "diagrams/controller_loop.h"
#include "diagrams/hardware_log_vector.h"
#include "diagrams/hardware_mode_request.h"
#include "plants/model/urdf_loader.h"
#include "systems/framework/diagram_builder.h"

namespace marlo::diagrams {
namespace {

// The URDF's joint ranges of the motor joints (a hip motor drives the hip
// abduction joint), widened by `margin`: the encoders of a robot pressed
// against its stops read a little beyond them.
void SetJointRanges(const std::filesystem::path& urdf, double margin,
                    systems::SensorLimits* limits) {
  const plants::RobotDescription robot = plants::LoadRobotDescription(urdf);
  for (int m = 0; m < systems::kNumMotors; ++m) {
    std::string joint(systems::kMotorNames[m]);
    if (m == systems::kRightHip || m == systems::kLeftHip) joint += "_abduction";
    const plants::Joint& j = robot.joint(joint);
    limits->motor_position_min[m] = j.lower - margin;
    limits->motor_position_max[m] = j.upper + margin;
  }
}

bool Unset(const systems::SensorLimits& limits) {
  for (int m = 0; m < systems::kNumMotors; ++m) {
    if (std::isfinite(limits.motor_position_min[m]) || std::isfinite(limits.motor_position_max[m]))
      return false;
  }
  return true;
}

}  // namespace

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
  MarloHardwareIoConfig hardware_config = config.hardware;
  if (Unset(hardware_config.limits)) {
    SetJointRanges(config.controller.urdf, config.joint_range_margin, &hardware_config.limits);
  }
  auto* hardware = builder.AddSystem<MarloHardwareIo>(hardware_config);
  // The controller's connections are the simulation's (controller_loop.h).
  const ControllerLoop loop = AddControllerLoop(
      builder, config.controller, config.speed_profile, config.log_period, nullptr,
      hardware->sensors_output(), hardware->motor_torque_input(), config.operator_command);
  builder.ExportOutput(hardware->hardware_status_output(), "hardware_status");
  auto* request = builder.AddSystem<HardwareModeRequest>(config.operator_request);
  builder.Connect(loop.controller->GetOutputPort("supervisor_status"), request->get_input_port(0));
  builder.Connect(request->get_output_port(0), hardware->mode_request_input());
  auto* hardware_row = builder.AddSystem<HardwareLogVector>();
  builder.Connect(hardware->hardware_status_output(), hardware_row->get_input_port(0));
  auto* hardware_log = builder.AddSystem<systems::VectorLogSink>(
      "hardware_log", static_cast<int>(HardwareLogColumns().size()), config.log_period,
      HardwareLogColumns());
  builder.Connect(hardware_row->get_output_port(0), hardware_log->get_input_port(0));
  hw.hardware_log = hardware_log;

  hw.hardware = hardware;
  hw.controller = loop.controller;
  hw.log = loop.log;
  hw.diagram = builder.Build();
  return hw;
}

}  // namespace marlo::diagrams
