#pragma once
// Internal to plants/simbody: the penalty contact of the foot spheres against
// a terrain height function, as a Simbody Force::Custom.
//
// Normal: Hunt-Crossley, f_n = k d^1.5 (1 + 1.5 c ddot), d the sphere's
// penetration below the terrain's tangent plane under its centre.
// Tangential: Coulomb friction with true sticking. While a foot is planted an
// anchor point on the terrain holds it through a spring-damper; once that
// force would exceed mu f_n it is capped there (sliding) and the anchor is
// dragged along (UpdateAnchors, once per plant period). A contact that starts
// within a step, before it has an anchor, gets regularized Coulomb friction
// -mu f_n v / sqrt(|v|^2 + v_t^2). A regularized law alone would let a
// loaded foot creep at a speed proportional to v_t (a robot on a 10 degree
// slope with mu = 0.6 slides about 0.3 v_t per second), and a small v_t makes
// the equations stiff; the anchor avoids both.

#include <Simbody.h>

#include <memory>
#include <vector>

#include "plants/simbody/internal/simbody_model.h"
#include "plants/simbody/internal/terrain_surface.h"
#include "plants/simbody/marlo_plant_options.h"

namespace marlo::plants::simbody_internal {

struct FootContactState {
  bool touching = false;
  double penetration = 0;         // m
  SimTK::Vec3 point{0};           // contact point on the terrain, world
  SimTK::Vec3 normal{0, 0, 1};    // terrain normal there
  SimTK::Vec3 force_on_foot{0};   // world, N, at `point`
  SimTK::Vec3 torque_on_foot{0};  // world, N m: the spin friction, along `normal`
  double elastic_energy = 0;      // J stored in the normal and anchor springs
};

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
  struct Anchor {
    bool valid = false;
    SimTK::Vec3 point{0};
  };
  Anchor GetAnchor(const SimTK::State& state, int foot) const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::GeneralForceSubsystem& forces_;
  std::vector<ContactPoint> feet_;
  std::shared_ptr<const TerrainSurface> terrain_;
  ContactParameters p_;
  // Four numbers per foot: valid flag and the anchor point.
  mutable SimTK::DiscreteVariableIndex anchors_;
};

}  // namespace marlo::plants::simbody_internal
