#pragma once
// PushDisturbance: a schedule of pushes on the robot's torso, as a force.
//
//        +------------------+
//        | PushDisturbance  | --> force (3, world frame, N)
//        +------------------+
// No inputs. The output at time t is the sum of the forces of every push
// whose window [start, start + duration) contains t (overlapping pushes add)
// and exactly zero outside all windows. It depends on the context's time
// only, so it has no direct feedthrough.
//
// Connected to a sampled plant (plants/simbody/marlo_plant.h), the force is
// read at each plant update and held over that update's period, so a push
// acts for round(duration / period) periods.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "systems/framework/leaf_system.h"

namespace marlo::systems {

struct PushEvent {
  double start = 0;                                 // s
  double duration = 0;                              // s, > 0
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // world frame, N
};

class PushDisturbance final : public LeafSystem {
 public:
  // Throws std::invalid_argument naming the system, the push index and the
  // field for a non-finite start or force, a negative start, or a duration
  // that is not positive and finite.
  PushDisturbance(std::string name, std::vector<PushEvent> pushes);

  const OutputPort& force_output() const { return get_output_port(0); }
  const std::vector<PushEvent>& pushes() const { return pushes_; }

  // The force at time t (what the output port gives in a context at t).
  Eigen::Vector3d ForceAt(double t) const;

 private:
  void CalcForce(const Context& context, Eigen::VectorXd* force) const;
  std::vector<PushEvent> pushes_;
};

}  // namespace marlo::systems
