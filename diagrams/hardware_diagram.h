#pragma once
// The hardware diagram: the robot's hardware I/O block in place of the
// plant, and the same walking controller diagram as the simulation
// (diagrams/walking_simulation.h), wired to it port for port.
//
//   speed profile --> command --+
//                               v
//        +-----------> [ WalkingController ] --motor_torque--> [ MarloHardwareIo ] <-- UDP -->
//        |                      |  supervisor_status                 ^  |    |
//        |                      +--> [ HardwareModeRequest ] --------+  |    +--> hardware_status
//        +------------------------------ sensors -----------------------+
//                                             log sink (WalkingLogColumns)
//
// HardwareModeRequest turns the controller's safe mode into damping
// commands (diagrams/hardware_mode_request.h). The block's motor-angle
// limits (SensorLimits) are the URDF's joint ranges unless set.
//
// The log has the simulation's columns; what only ground truth knows (base
// pose, v_hip, terrain_under_torso) is NaN, q_/dq_ are the encoders as the
// controller's estimate last read them, push is 0 (walking_log_vector.h).

#include <functional>
#include <memory>
#include <vector>

#include "diagrams/speed_profile.h"
#include "diagrams/walking_controller.h"
#include "systems/framework/diagram.h"
#include "systems/hardware/marlo_hardware_io.h"
#include "systems/primitives/vector_log_sink.h"

namespace marlo::diagrams {

struct HardwareDiagramConfig {
  WalkingControllerConfig controller;
  systems::MarloHardwareIoConfig hardware;  // its period is the controller's
  std::vector<SpeedSegment> speed_profile;  // at least one segment
  double log_period = 1e-3;                 // s
  // When hardware.limits has no motor ranges: the URDF's joint ranges
  // widened by this (rad).
  double joint_range_margin = 0.2;
  // A live operator (an operator console): its command replaces the speed
  // profile, and its request (damping, estop) goes to the block first.
  std::function<systems::OperatorCommand(double)> operator_command;
  std::function<systems::CommandRequest()> operator_request;
};

struct HardwareDiagram {
  std::unique_ptr<systems::Diagram> diagram;  // exports hardware_status, supervisor_status
  const systems::MarloHardwareIo* hardware = nullptr;
  const systems::Diagram* controller = nullptr;  // the WalkingController diagram
  const systems::VectorLogSink* log = nullptr;   // columns: WalkingLogColumns()
  // The same instants, columns HardwareLogColumns() (hardware_log_vector.h).
  const systems::VectorLogSink* hardware_log = nullptr;
};

// Throws naming the field on bad input (a period that differs from the
// controller's, an empty speed profile, the controller's own errors).
HardwareDiagram MakeHardwareDiagram(const HardwareDiagramConfig& config);

}  // namespace marlo::diagrams
