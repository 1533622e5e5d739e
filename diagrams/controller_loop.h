#pragma once
// The part of a walking diagram that does not depend on what the controller
// drives: the walking controller, the operator command source, the log row
// and its sink, wired to a robot side that offers a sensor output and a motor
// torque input (the MARLO plant or the hardware I/O block). The simulation
// and the hardware diagram both build on it, so they cannot wire the
// controller differently.
//
//   speed profile --> command --+------------------------------+
//                               v                              v
//   sensors --> [ WalkingController ] --motor_torque--> robot   [ WalkingLogVector ] --> [ log ]
//                       |  control_state, motor_torque --------^
//                       +--> supervisor_status (exported)

#include <functional>
#include <memory>
#include <vector>

#include "diagrams/speed_profile.h"
#include "diagrams/walking_controller.h"
#include "plants/terrain/terrain.h"
#include "systems/framework/diagram_builder.h"
#include "systems/primitives/vector_log_sink.h"

namespace marlo::diagrams {

class OperatorCommandSource;
class WalkingLogVector;

struct ControllerLoop {
  systems::Diagram* controller = nullptr;
  OperatorCommandSource* operator_source = nullptr;
  WalkingLogVector* log_row = nullptr;  // its ground_truth and push inputs are the caller's
  systems::VectorLogSink* log = nullptr;
};

// Adds the blocks to `builder` and connects them to `sensors` and
// `motor_torque`; exports "supervisor_status". `terrain` may be null (no
// terrain column in the log). `live_command`, when set, is the operator
// instead of `speed_profile` (an operator console).
ControllerLoop AddControllerLoop(systems::DiagramBuilder& builder,
                                 const WalkingControllerConfig& controller,
                                 const std::vector<SpeedSegment>& speed_profile, double log_period,
                                 std::shared_ptr<const plants::Terrain> terrain,
                                 const systems::OutputPort& sensors,
                                 const systems::InputPort& motor_torque,
                                 std::function<systems::OperatorCommand(double)> live_command = {});

}  // namespace marlo::diagrams
