#include "plants/model/multibody_options.h"

#include <cmath>
#include <stdexcept>

namespace marlo::plants {

void MultibodyOptions::Validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("MultibodyOptions: " + what);
  };
  require(std::isfinite(gravity) && gravity >= 0,
          "gravity must be finite and >= 0 m/s^2, found " + std::to_string(gravity));
  require(
      std::isfinite(joint_limit_stiffness) && joint_limit_stiffness > 0,
      "joint_limit_stiffness must be > 0 N m/rad, found " + std::to_string(joint_limit_stiffness));
  require(std::isfinite(joint_limit_dissipation) && joint_limit_dissipation >= 0,
          "joint_limit_dissipation must be >= 0 s/rad, found " +
              std::to_string(joint_limit_dissipation));
}

}  // namespace marlo::plants
