#pragma once
// HardwareLogVector: the hardware I/O block's side of a log row, logged
// beside the walking log's columns (hardware_diagram.h).
//
//   hardware_status (HardwareStatus) --> +-------------------+
//                                        | HardwareLogVector | --> row
//                                        [HardwareLogColumns().size()]
//                                        +-------------------+
//
// Columns: hw_mode (the last command's mode: 0 run, 1 damping, 2 estop),
// hw_fault (the open fault's number in the fault history, 1 the first; 0
// none), hw_commands_sent, hw_packets_accepted.

#include <string>
#include <vector>

#include "systems/framework/leaf_system.h"

namespace marlo::diagrams {

std::vector<std::string> HardwareLogColumns();

class HardwareLogVector final : public systems::LeafSystem {
 public:
  explicit HardwareLogVector(std::string name = "hardware_log_row");
};

}  // namespace marlo::diagrams
