#include "plants/simbody/internal/foot_contact_law.h"

#include <algorithm>
#include <cmath>

namespace marlo::plants::simbody_internal {

FootContactState EvaluateFootContact(const TerrainSurface& terrain, const ContactParameters& p,
                                     double radius, const FootMotion& foot,
                                     const ContactAnchor& anchor) {
  FootContactState out;
  const Eigen::Vector3d& centre = foot.centre;
  const double h = terrain.height(centre.x(), centre.y());
  const Eigen::Vector3d n = terrain.normal(centre.x(), centre.y());
  // Distance of the centre from the terrain's tangent plane under it.
  const double distance = (centre.z() - h) * n.z();
  const double depth = radius - distance;
  out.normal = n;
  out.point = centre - distance * n;
  if (depth <= 0) return out;
  out.touching = true;
  out.penetration = depth;

  const Eigen::Vector3d v = foot.centre_velocity + foot.angular_velocity.cross(out.point - centre);
  const double v_n = v.dot(n);
  const double elastic = p.stiffness * std::pow(depth, 1.5);
  const double f_n = std::max(0.0, elastic * (1 - 1.5 * p.dissipation * v_n));
  const Eigen::Vector3d v_t = v - v_n * n;
  const double limit = p.friction * f_n;

  Eigen::Vector3d f_t = Eigen::Vector3d::Zero();
  double anchor_energy = 0;
  if (anchor.valid) {
    Eigen::Vector3d d = out.point - anchor.point;
    d -= d.dot(n) * n;
    const Eigen::Vector3d stick = -p.tangential_stiffness * d - p.tangential_damping * v_t;
    const double stick_norm = stick.norm();
    f_t = stick_norm > limit ? Eigen::Vector3d(stick * (limit / stick_norm)) : stick;
    anchor_energy = 0.5 * p.tangential_stiffness * d.squaredNorm();
  } else {
    const double speed = v_t.norm();
    const double vt = p.transition_velocity;
    f_t = -limit / std::sqrt(speed * speed + vt * vt) * v_t;
  }
  out.force_on_foot = f_n * n + f_t;
  if (p.spin_friction) {
    const double patch_radius = std::sqrt(radius * depth);
    const double max_torque = 3 * M_PI / 16 * p.friction * f_n * patch_radius;
    const double spin = foot.angular_velocity.dot(n);
    const double w = p.spin_transition_rate;
    out.torque_on_foot = -max_torque * spin / std::sqrt(spin * spin + w * w) * n;
  }
  out.elastic_energy = 0.4 * p.stiffness * std::pow(depth, 2.5) + anchor_energy;
  return out;
}

ContactAnchor NextContactAnchor(const FootContactState& c, const ContactAnchor& anchor,
                                const ContactParameters& p) {
  if (!c.touching) return {};  // released
  ContactAnchor next{true, c.point};
  if (anchor.valid) {
    Eigen::Vector3d d = c.point - anchor.point;
    d -= d.dot(c.normal) * c.normal;
    const double stretch = d.norm();
    const double limit = p.friction * c.force_on_foot.dot(c.normal);
    // Sliding: drag the anchor so the spring alone holds exactly mu f_n.
    next.point = p.tangential_stiffness * stretch > limit && stretch > 0
                     ? Eigen::Vector3d(c.point - d * (std::max(limit, 0.0) /
                                                      (p.tangential_stiffness * stretch)))
                     : anchor.point;
  }
  return next;
}

}  // namespace marlo::plants::simbody_internal
