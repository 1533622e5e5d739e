#include "plants/simbody/internal/terrain_contact.h"

namespace marlo::plants::simbody_internal {

TerrainContactForce::TerrainContactForce(const SimTK::SimbodyMatterSubsystem& matter,
                                         SimTK::GeneralForceSubsystem& forces,
                                         std::vector<ContactPoint> feet,
                                         std::shared_ptr<const TerrainSurface> terrain,
                                         const ContactParameters& parameters)
    : matter_(matter),
      forces_(forces),
      feet_(std::move(feet)),
      terrain_(std::move(terrain)),
      p_(parameters) {}

void TerrainContactForce::realizeTopology(SimTK::State& state) const {
  anchors_ = forces_.allocateDiscreteVariable(
      state, SimTK::Stage::Dynamics,
      new SimTK::Value<SimTK::Vector>(SimTK::Vector(4 * static_cast<int>(feet_.size()), 0.0)));
}

ContactAnchor TerrainContactForce::GetAnchor(const SimTK::State& state, int foot) const {
  const SimTK::Vector& a =
      SimTK::Value<SimTK::Vector>::downcast(forces_.getDiscreteVariable(state, anchors_)).get();
  return {a[4 * foot] != 0, Eigen::Vector3d(a[4 * foot + 1], a[4 * foot + 2], a[4 * foot + 3])};
}

FootContactState TerrainContactForce::Evaluate(const SimTK::State& state, int foot) const {
  const ContactPoint& f = feet_[foot];
  const SimTK::MobilizedBody& body = matter_.getMobilizedBody(f.body);
  FootMotion motion;
  motion.centre = ToEigen(body.findStationLocationInGround(state, f.station));
  motion.centre_velocity = ToEigen(body.findStationVelocityInGround(state, f.station));
  motion.angular_velocity = ToEigen(body.getBodyAngularVelocity(state));
  return EvaluateFootContact(*terrain_, p_, f.radius, motion, GetAnchor(state, foot));
}

void TerrainContactForce::calcForce(const SimTK::State& state,
                                    SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                    SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  for (int i = 0; i < num_feet(); ++i) {
    const FootContactState c = Evaluate(state, i);
    if (!c.touching) continue;
    const SimTK::MobilizedBody& body = matter_.getMobilizedBody(feet_[i].body);
    body.applyForceToBodyPoint(state, ~body.getBodyTransform(state) * ToVec3(c.point),
                               ToVec3(c.force_on_foot), body_forces);
    body.applyBodyTorque(state, ToVec3(c.torque_on_foot), body_forces);
  }
}

SimTK::Real TerrainContactForce::calcPotentialEnergy(const SimTK::State& state) const {
  // The springs' energy depends on positions only: the law at rest.
  double energy = 0;
  for (int i = 0; i < num_feet(); ++i) {
    const ContactPoint& f = feet_[i];
    FootMotion motion;
    motion.centre =
        ToEigen(matter_.getMobilizedBody(f.body).findStationLocationInGround(state, f.station));
    energy +=
        EvaluateFootContact(*terrain_, p_, f.radius, motion, GetAnchor(state, i)).elastic_energy;
  }
  return energy;
}

void TerrainContactForce::UpdateAnchors(SimTK::State& state) const {
  // Read everything first: updating the variable invalidates the cache.
  std::vector<ContactAnchor> next(feet_.size());
  for (int i = 0; i < num_feet(); ++i)
    next[i] = NextContactAnchor(Evaluate(state, i), GetAnchor(state, i), p_);
  SimTK::Vector& a =
      SimTK::Value<SimTK::Vector>::updDowncast(forces_.updDiscreteVariable(state, anchors_)).upd();
  for (int i = 0; i < num_feet(); ++i) {
    a[4 * i] = next[i].valid ? 1 : 0;
    for (int k = 0; k < 3; ++k) a[4 * i + 1 + k] = next[i].valid ? next[i].point[k] : 0.0;
  }
}

void TerrainContactForce::ResetAnchors(SimTK::State& state) const {
  SimTK::Vector& a =
      SimTK::Value<SimTK::Vector>::updDowncast(forces_.updDiscreteVariable(state, anchors_)).upd();
  a = 0.0;
}

}  // namespace marlo::plants::simbody_internal
