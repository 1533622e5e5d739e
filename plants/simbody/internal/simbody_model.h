#pragma once
// Internal to plants/simbody: the Simbody system a RobotDescription turns into,
// and the builder that makes it. Only .cc files of plants/simbody include this
// header (it pulls in all of Simbody); everything else uses the pimpl classes
// MultibodyModel and MarloMultibody.

#include <Simbody.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "plants/model/multibody_options.h"
#include "plants/model/robot_description.h"

namespace marlo::plants::simbody_internal {

// Where a URDF link ended up: links joined by fixed joints are merged into one
// Simbody body (fewer bodies, same dynamics), so a link is a body plus the
// link frame's pose in that body's frame.
struct LinkBody {
  SimTK::MobilizedBodyIndex body;
  SimTK::Transform X_BL;  // link frame in the body frame
};

// A joint that kept its mobility (one coordinate: revolute, continuous or
// prismatic) or a multi-coordinate root.
struct JointMobility {
  SimTK::MobilizedBodyIndex body;
  bool locked = false;  // replaced by a weld at zero (MultibodyOptions::locked_joints)
};

// The rotor of a geared actuator: a body of axial inertia J_m spinning on the
// housing (the joint's parent body) about the joint axis, its speed tied to
// the joint's by u_rotor = N u_joint. Its kinetic energy is then exactly
// 1/2 J_m (w_housing . axis + N qdot)^2, which a reflected inertia added to
// the link would get wrong (it would spin with the housing at N^2 J_m).
struct Rotor {
  std::string actuator;
  SimTK::MobilizedBodyIndex body;
};

// A loop closure's two points, each on its body (body frame).
struct LoopPoints {
  SimTK::MobilizedBodyIndex body1;
  SimTK::Vec3 point1;
  SimTK::MobilizedBodyIndex body2;
  SimTK::Vec3 point2;
};

struct ContactPoint {
  std::string name;
  SimTK::MobilizedBodyIndex body;
  SimTK::Vec3 station;  // sphere centre in the body frame
  double radius = 0;
};

// Owns the system and its subsystems. Built by BuildSimbodyModel; the caller
// may add more force elements and must then call realizeTopology().
struct SimbodyModel {
  SimbodyModel() : matter(system), forces(system) {}
  SimbodyModel(const SimbodyModel&) = delete;
  SimbodyModel& operator=(const SimbodyModel&) = delete;

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  // Generalized and body forces applied from outside (joint torques, pushes).
  SimTK::Force::DiscreteForces applied;

  std::map<std::string, LinkBody> links;
  std::map<std::string, JointMobility> joints;  // every non-fixed joint
  std::vector<std::string> mobile_joint_names;  // unlocked joints, in description order
  SimTK::MobilizedBodyIndex root;
  std::vector<Rotor> rotors;
  std::vector<SimTK::ConstraintIndex> loop_constraints;
  int loop_equations = 0;
  std::vector<LoopPoints> loop_points;
  std::vector<ContactPoint> contacts;
  double total_mass = 0;  // of the description's links (rotors are massless)
};

// Builds bodies, mobilizers, loop closures, rotors, joint limits and gravity.
// Throws std::invalid_argument naming the element for what Simbody cannot
// represent (e.g. a planar loop whose axes disagree).
std::unique_ptr<SimbodyModel> BuildSimbodyModel(const RobotDescription& robot,
                                                const MultibodyOptions& options);

// Conversions between Eigen (the project's types) and SimTK.
inline SimTK::Vec3 ToVec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Vector3d ToEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
SimTK::Transform ToTransform(const Eigen::Isometry3d& pose);
Eigen::Isometry3d ToIsometry(const SimTK::Transform& X);

// The joint's single q and u indices in the state (the joint must be mobile).
SimTK::QIndex JointQIndex(const SimbodyModel& model, const SimTK::State& state,
                          const std::string& joint);
SimTK::UIndex JointUIndex(const SimbodyModel& model, const SimTK::State& state,
                          const std::string& joint);

// Root pose (world from root link) and velocity (angular, and linear of the
// root frame's origin, world axes); the planar root takes the in-plane part.
// The state must be realized to Position for the velocity.
void SetRootTransform(const SimbodyModel& model, SimTK::State& state, const SimTK::Transform& X_GB);
void SetRootVelocity(const SimbodyModel& model, SimTK::State& state, const SimTK::Vec3& angular,
                     const SimTK::Vec3& linear);

// Largest distance between a loop closure's two points, in m (whatever
// equations enforce the loop).
double LoopConstraintError(const SimbodyModel& model, const SimTK::State& state);

}  // namespace marlo::plants::simbody_internal
