#include "diagrams/hardware_log_vector.h"

#include "systems/hardware/marlo_hardware_io.h"

namespace marlo::diagrams {

std::vector<std::string> HardwareLogColumns() {
  return {"hw_mode", "hw_fault", "hw_commands_sent", "hw_packets_accepted"};
}

HardwareLogVector::HardwareLogVector(std::string name) : LeafSystem(std::move(name)) {
  DeclareAbstractInputPort<systems::HardwareStatus>("hardware_status");
  DeclareVectorOutputPort(
      "row", static_cast<int>(HardwareLogColumns().size()),
      [this](const systems::Context& context, Eigen::VectorXd* row) {
        const auto& status = get_input_port(0).Eval<systems::HardwareStatus>(context);
        const auto* faults = status.faults.get();
        const bool open = faults && !faults->empty() && faults->back().open;
        (*row)[0] = static_cast<double>(status.last_mode);
        (*row)[1] = open ? static_cast<double>(faults->size()) : 0.0;
        (*row)[2] = static_cast<double>(status.commands_sent);
        (*row)[3] = static_cast<double>(status.packets_accepted);
      },
      systems::DirectFeedthrough::All(), HardwareLogColumns());
}

}  // namespace marlo::diagrams
