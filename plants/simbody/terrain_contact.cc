#include "plants/simbody/internal/terrain_contact.h"

#include <cmath>

namespace marlo::plants::simbody_internal {

using SimTK::Vec3;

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

TerrainContactForce::Anchor TerrainContactForce::GetAnchor(const SimTK::State& state,
                                                           int foot) const {
  const SimTK::Vector& a =
      SimTK::Value<SimTK::Vector>::downcast(forces_.getDiscreteVariable(state, anchors_)).get();
  return {a[4 * foot] != 0, Vec3(a[4 * foot + 1], a[4 * foot + 2], a[4 * foot + 3])};
}

FootContactState TerrainContactForce::Evaluate(const SimTK::State& state, int foot) const {
  FootContactState out;
  const ContactPoint& f = feet_[foot];
  const SimTK::MobilizedBody& body = matter_.getMobilizedBody(f.body);
  const Vec3 centre = body.findStationLocationInGround(state, f.station);
  const double h = terrain_->height(centre[0], centre[1]);
  const Eigen::Vector3d n_e = terrain_->normal(centre[0], centre[1]);
  const Vec3 n(n_e.x(), n_e.y(), n_e.z());
  // Distance of the centre from the terrain's tangent plane under it.
  const double distance = (centre[2] - h) * n[2];
  const double depth = f.radius - distance;
  out.normal = n;
  out.point = centre - distance * n;
  if (depth <= 0) return out;
  out.touching = true;
  out.penetration = depth;

  const Vec3 station_B = ~body.getBodyTransform(state) * out.point;
  const Vec3 v = body.findStationVelocityInGround(state, station_B);
  const double v_n = SimTK::dot(v, n);
  const double elastic = p_.stiffness * std::pow(depth, 1.5);
  const double f_n = std::max(0.0, elastic * (1 - 1.5 * p_.dissipation * v_n));
  const Vec3 v_t = v - v_n * n;
  const double limit = p_.friction * f_n;

  Vec3 f_t(0);
  const Anchor anchor = GetAnchor(state, foot);
  double anchor_energy = 0;
  if (anchor.valid) {
    Vec3 d = out.point - anchor.point;
    d -= SimTK::dot(d, n) * n;
    const Vec3 stick = -p_.tangential_stiffness * d - p_.tangential_damping * v_t;
    const double stick_norm = stick.norm();
    f_t = stick_norm > limit ? stick * (limit / stick_norm) : stick;
    anchor_energy = 0.5 * p_.tangential_stiffness * d.normSqr();
  } else {
    const double speed = v_t.norm();
    const double vt = p_.transition_velocity;
    f_t = -limit / std::sqrt(speed * speed + vt * vt) * v_t;
  }
  out.force_on_foot = f_n * n + f_t;
  if (p_.spin_friction) {
    const double patch_radius = std::sqrt(f.radius * depth);
    const double max_torque = 3 * SimTK::Pi / 16 * p_.friction * f_n * patch_radius;
    const double spin = SimTK::dot(body.getBodyAngularVelocity(state), n);
    const double w = p_.spin_transition_rate;
    out.torque_on_foot = -max_torque * spin / std::sqrt(spin * spin + w * w) * n;
  }
  out.elastic_energy = 0.4 * p_.stiffness * std::pow(depth, 2.5) + anchor_energy;
  return out;
}

void TerrainContactForce::calcForce(const SimTK::State& state,
                                    SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                    SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  for (int i = 0; i < num_feet(); ++i) {
    const FootContactState c = Evaluate(state, i);
    if (!c.touching) continue;
    const SimTK::MobilizedBody& body = matter_.getMobilizedBody(feet_[i].body);
    body.applyForceToBodyPoint(state, ~body.getBodyTransform(state) * c.point, c.force_on_foot,
                               body_forces);
    body.applyBodyTorque(state, c.torque_on_foot, body_forces);
  }
}

SimTK::Real TerrainContactForce::calcPotentialEnergy(const SimTK::State& state) const {
  double energy = 0;
  for (int i = 0; i < num_feet(); ++i) {
    const ContactPoint& f = feet_[i];
    const Vec3 centre =
        matter_.getMobilizedBody(f.body).findStationLocationInGround(state, f.station);
    const double depth = f.radius - (centre[2] - terrain_->height(centre[0], centre[1])) *
                                        terrain_->normal(centre[0], centre[1]).z();
    if (depth <= 0) continue;
    energy += 0.4 * p_.stiffness * std::pow(depth, 2.5);
    const Anchor anchor = GetAnchor(state, i);
    if (anchor.valid) {
      // The anchor spring's energy needs the contact point, which depends
      // only on positions.
      const Eigen::Vector3d n_e = terrain_->normal(centre[0], centre[1]);
      const Vec3 n(n_e.x(), n_e.y(), n_e.z());
      const double distance = f.radius - depth;
      Vec3 d = centre - distance * n - anchor.point;
      d -= SimTK::dot(d, n) * n;
      energy += 0.5 * p_.tangential_stiffness * d.normSqr();
    }
  }
  return energy;
}

void TerrainContactForce::UpdateAnchors(SimTK::State& state) const {
  // Read everything first: updating the variable invalidates the cache.
  std::vector<double> next(4 * feet_.size(), 0.0);
  for (int i = 0; i < num_feet(); ++i) {
    const FootContactState c = Evaluate(state, i);
    const Anchor anchor = GetAnchor(state, i);
    if (!c.touching) continue;  // released
    Vec3 point = c.point;
    if (anchor.valid) {
      Vec3 d = c.point - anchor.point;
      d -= SimTK::dot(d, c.normal) * c.normal;
      const double stretch = d.norm();
      const double limit = p_.friction * SimTK::dot(c.force_on_foot, c.normal);
      // Sliding: drag the anchor so the spring alone holds exactly mu f_n.
      point = p_.tangential_stiffness * stretch > limit && stretch > 0
                  ? c.point - d * (std::max(limit, 0.0) / (p_.tangential_stiffness * stretch))
                  : anchor.point;
    }
    next[4 * i] = 1;
    next[4 * i + 1] = point[0];
    next[4 * i + 2] = point[1];
    next[4 * i + 3] = point[2];
  }
  SimTK::Vector& a =
      SimTK::Value<SimTK::Vector>::updDowncast(forces_.updDiscreteVariable(state, anchors_)).upd();
  for (int k = 0; k < a.size(); ++k) a[k] = next[k];
}

void TerrainContactForce::ResetAnchors(SimTK::State& state) const {
  SimTK::Vector& a =
      SimTK::Value<SimTK::Vector>::updDowncast(forces_.updDiscreteVariable(state, anchors_)).upd();
  a = 0.0;
}

}  // namespace marlo::plants::simbody_internal
