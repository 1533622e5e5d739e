#pragma once
// Internal to plants/simbody: the penalty contact law of a foot sphere
// against a terrain height function, engine-free, shared by the Simbody force
// element (terrain_contact.h) and the joint-space engine
// (marlo_joint_space_engine.h). A plain C++17 header.
//
// Normal: Hunt-Crossley, f_n = k d^1.5 (1 + 1.5 c ddot), d the sphere's
// penetration below the terrain's tangent plane under its centre.
// Tangential: Coulomb friction with true sticking. While a foot is planted an
// anchor point on the terrain holds it through a spring-damper; once that
// force would exceed mu f_n it is capped there (sliding) and the anchor is
// dragged along (NextAnchor, once per plant period). A contact that starts
// within a step, before it has an anchor, gets regularized Coulomb friction
// -mu f_n v / sqrt(|v|^2 + v_t^2). A regularized law alone would let a
// loaded foot creep at a speed proportional to v_t (a robot on a 10 degree
// slope with mu = 0.6 slides about 0.3 v_t per second), and a small v_t makes
// the equations stiff; the anchor avoids both.
// Spin: Coulomb friction over the Hertz patch (radius sqrt(R d)) resists
// turning about the normal with at most (3 pi / 16) mu f_n sqrt(R d).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "plants/simbody/internal/terrain_surface.h"
#include "plants/simbody/marlo_plant_options.h"

namespace marlo::plants::simbody_internal {

struct ContactAnchor {
  bool valid = false;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // on the terrain, world
};

struct FootContactState {
  bool touching = false;
  double penetration = 0;                                    // m
  Eigen::Vector3d point = Eigen::Vector3d::Zero();           // contact point on the terrain
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();         // terrain normal there
  Eigen::Vector3d force_on_foot = Eigen::Vector3d::Zero();   // world, N, at `point`
  Eigen::Vector3d torque_on_foot = Eigen::Vector3d::Zero();  // world, N m, along `normal`
  double elastic_energy = 0;  // J stored in the normal and anchor springs
};

// The foot body's motion at the sphere: its centre, the velocity of the body
// point at the centre and the body's angular velocity, all world.
struct FootMotion {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
};

FootContactState EvaluateFootContact(const TerrainSurface& terrain,
                                     const ContactParameters& parameters, double radius,
                                     const FootMotion& foot, const ContactAnchor& anchor);

// The anchor for the next period: planted where a new contact touches, kept
// while the foot sticks, dragged so the spring holds exactly mu f_n while it
// slides, released when the foot leaves.
ContactAnchor NextContactAnchor(const FootContactState& contact, const ContactAnchor& anchor,
                                const ContactParameters& parameters);

}  // namespace marlo::plants::simbody_internal
