#pragma once
// Internal to plants/simbody: the terrain as the contact model sees it. A
// plain C++17 header (no terrain.h, no Simbody) so both sides of the library
// can include it: plants/simbody/CMakeLists.txt says why there are two.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>

namespace marlo::plants::simbody_internal {

struct TerrainSurface {
  std::function<double(double, double)> height;
  std::function<Eigen::Vector3d(double, double)> normal;  // unit, upward
  // Set when the terrain is a single plane (flat, whole-plane slope).
  struct Plane {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  };
  std::optional<Plane> plane;
  std::string name;  // for messages
};

}  // namespace marlo::plants::simbody_internal
