// The C++20 side of MarloMultibody: everything that needs
// plants/terrain/terrain.h (C++20), which the Simbody side cannot include.

#include <cmath>
#include <memory>
#include <stdexcept>

#include "plants/simbody/internal/terrain_surface.h"
#include "plants/simbody/marlo_multibody.h"
#include "plants/terrain/terrain.h"

namespace marlo::plants {
namespace {

std::shared_ptr<const simbody_internal::TerrainSurface> MakeSurface(
    std::shared_ptr<const Terrain> terrain) {
  auto surface = std::make_shared<simbody_internal::TerrainSurface>();
  surface->height = [terrain](double x, double y) { return terrain->Height(x, y); };
  surface->normal = [terrain](double x, double y) { return terrain->Normal(x, y); };
  surface->name = std::string("a ") + TerrainKindName(terrain->kind()) + " terrain";
  if (terrain->kind() == TerrainKind::kFlat) {
    surface->plane = simbody_internal::TerrainSurface::Plane{
        Eigen::Vector3d(0, 0, terrain->flat().height), Eigen::Vector3d::UnitZ()};
  } else if (terrain->kind() == TerrainKind::kSlope && terrain->slope().whole_plane) {
    const double x = 0, y = 0;
    surface->plane = simbody_internal::TerrainSurface::Plane{
        Eigen::Vector3d(x, y, terrain->Height(x, y)), terrain->Normal(x, y)};
  }
  return surface;
}

}  // namespace

MarloMultibody::MarloMultibody(const RobotDescription& robot, const Terrain& terrain,
                               const MarloPlantOptions& options)
    : MarloMultibody(robot, std::make_shared<const Terrain>(terrain),
                     MakeSurface(std::make_shared<const Terrain>(terrain)), options) {}

}  // namespace marlo::plants
