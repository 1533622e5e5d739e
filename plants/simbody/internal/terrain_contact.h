#pragma once
// Internal to plants/simbody: the penalty contact of the foot spheres against
// a terrain height function, as a Simbody Force::Custom.
//
// The law itself is engine-free: foot_contact_law.h.

#include <Simbody.h>

#include <memory>
#include <vector>

#include "plants/simbody/internal/foot_contact_law.h"
#include "plants/simbody/internal/simbody_model.h"
#include "plants/simbody/internal/terrain_surface.h"
#include "plants/simbody/marlo_plant_options.h"

namespace marlo::plants::simbody_internal {

class TerrainContactForce : public SimTK::Force::Custom::Implementation {
 public:
  TerrainContactForce(const SimTK::SimbodyMatterSubsystem& matter,
                      SimTK::GeneralForceSubsystem& forces, std::vector<ContactPoint> feet,
                      std::shared_ptr<const TerrainSurface> terrain,
                      const ContactParameters& parameters);

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
  void realizeTopology(SimTK::State& state) const override;

  int num_feet() const { return static_cast<int>(feet_.size()); }
  // Needs the state realized to Velocity.
  FootContactState Evaluate(const SimTK::State& state, int foot) const;
  // Plants, drags or releases each foot's anchor from the current state
  // (realized to Velocity); call between integrator steps only.
  void UpdateAnchors(SimTK::State& state) const;
  void ResetAnchors(SimTK::State& state) const;

 private:
  ContactAnchor GetAnchor(const SimTK::State& state, int foot) const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::GeneralForceSubsystem& forces_;
  std::vector<ContactPoint> feet_;
  std::shared_ptr<const TerrainSurface> terrain_;
  ContactParameters p_;
  // Four numbers per foot: valid flag and the anchor point.
  mutable SimTK::DiscreteVariableIndex anchors_;
};

}  // namespace marlo::plants::simbody_internal
