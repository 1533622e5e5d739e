#pragma once
// HardwareModeRequest: what the controller side asks of the hardware I/O
// block's commands. The walking controller's safe mode (the supervisor not
// walking: no data yet, stale or invalid data, a fall, an operator stop)
// asks for damping, so the robot damps its joints on its own encoders
// instead of receiving the tracker's torques computed from data the
// controller no longer trusts (zero torques when its estimate is invalid).
//
//   supervisor_status (SupervisorStatus) --> +---------------------+
//                                            | HardwareModeRequest | --> mode_request
//                                            +---------------------+     (CommandRequest)
//
// An operator's request (an operator console), when given, comes first: its
// estop, then its damping, then the supervisor's safe mode.

#include <functional>

#include "systems/framework/leaf_system.h"
#include "systems/hardware/marlo_hardware_io.h"

namespace marlo::diagrams {

class HardwareModeRequest final : public systems::LeafSystem {
 public:
  explicit HardwareModeRequest(std::function<systems::CommandRequest()> operator_request = {},
                               std::string name = "mode_request");

 private:
  std::function<systems::CommandRequest()> operator_request_;
};

}  // namespace marlo::diagrams
