#include "systems/primitives/push_disturbance.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace marlo::systems {
namespace {

std::string Describe(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

PushDisturbance::PushDisturbance(std::string name, std::vector<PushEvent> pushes)
    : LeafSystem(std::move(name)), pushes_(std::move(pushes)) {
  for (std::size_t i = 0; i < pushes_.size(); ++i) {
    const PushEvent& push = pushes_[i];
    const std::string where =
        "PushDisturbance '" + get_name() + "': pushes[" + std::to_string(i) + "].";
    if (!std::isfinite(push.start) || push.start < 0) {
      throw std::invalid_argument(where + "start: expected a finite time >= 0 s, found " +
                                  Describe(push.start));
    }
    if (!std::isfinite(push.duration) || push.duration <= 0) {
      throw std::invalid_argument(where + "duration: expected a finite duration > 0 s, found " +
                                  Describe(push.duration));
    }
    if (!push.force.allFinite()) {
      throw std::invalid_argument(where + "force: expected finite components, found (" +
                                  Describe(push.force.x()) + ", " + Describe(push.force.y()) +
                                  ", " + Describe(push.force.z()) + ")");
    }
  }
  DeclareVectorOutputPort("force", 3, &PushDisturbance::CalcForce, DirectFeedthrough::None(),
                          {"push_x", "push_y", "push_z"});
}

Eigen::Vector3d PushDisturbance::ForceAt(double t) const {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const PushEvent& push : pushes_) {
    if (t >= push.start && t < push.start + push.duration) total += push.force;
  }
  return total;
}

void PushDisturbance::CalcForce(const Context& context, Eigen::VectorXd* force) const {
  *force = ForceAt(context.get_time());
}

}  // namespace marlo::systems
