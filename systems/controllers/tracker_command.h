#pragma once
// What the gait supervisor tells the HZD tracker each tick.

#include <Eigen/Core>

namespace marlo::systems {

enum class ControllerMode {
  kWalk,     // track the virtual constraints of `alpha`
  kDamping,  // the safe mode: motor torques oppose joint rates only
  kZero,     // no torque at all
};

struct TrackerCommand {
  ControllerMode mode = ControllerMode::kDamping;
  long step_index = -1;  // the step `alpha` belongs to
  double heading = 0;    // rad, the torso yaw to steer towards (OperatorCommand::target_heading)
  Eigen::Matrix<double, 30, 1> alpha = Eigen::Matrix<double, 30, 1>::Zero();  // gait/bezier.h order
};

}  // namespace marlo::systems
