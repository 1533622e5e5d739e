#pragma once
// A robot as the URDF describes it, plus the project's extensions (loop
// closures, actuators, contact spheres), with no physics engine in sight: the
// Simbody builder, the rigid gait-design model and the renderer all read this.
//
// Conventions (docs/model.md): world and URDF frames are x forward, y left,
// z up. Sagittal angles (torso pitch, leg motor angles) turn about +y, so a
// positive pitch leans the torso forward and a positive leg motor angle swings
// the foot backward; a hip abduction angle turns about +x.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace marlo::plants {

struct Inertial {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // in the link frame
  // Inertia about the centre of mass, in the link frame's axes (the URDF
  // inertial origin's rotation already applied).
  Eigen::Matrix3d inertia_about_com = Eigen::Matrix3d::Zero();
};

struct VisualShape {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind = Kind::kBox;
  // Box: full side lengths. Cylinder: (radius, length, 0), axis along local z.
  // Sphere: (radius, 0, 0). Mesh: scale.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  std::string mesh_file;  // absolute path, for kMesh (as written in the URDF when missing)
  // A mesh the loader could not find (see RobotDescription::warnings): the
  // dynamics do not need it; the renderer draws a placeholder.
  bool mesh_missing = false;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
};

struct Link {
  std::string name;
  // False for a link without <inertial>, or with a zero mass and zero
  // inertia (a massless frame such as a fixed base or a tool flange); its
  // `inertial` is then all zeros.
  bool has_inertial = false;
  Inertial inertial;
  std::vector<VisualShape> visuals;
};

struct Joint {
  enum class Type { kRevolute, kContinuous, kPrismatic, kFixed, kFloating, kPlanar };
  std::string name;
  Type type = Type::kFixed;
  std::string parent;
  std::string child;
  // Pose of the joint frame (= the child link frame at zero joint angle) in
  // the parent link frame.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit, in the joint frame
  double lower = 0, upper = 0;                      // rad or m (revolute, prismatic)
  double effort = 0, velocity = 0;                  // joint-side limits, 0 = none
  double damping = 0, friction = 0;
};

// <loop> (project extension): closes a kinematic loop the URDF tree cannot
// express by making a point on one link coincide with a point on another,
// leaving rotation about `axis` (in link1's frame) free: a revolute joint.
struct LoopClosure {
  std::string name;
  std::string link1, link2;
  Eigen::Vector3d point1 = Eigen::Vector3d::Zero();  // in link1's frame
  Eigen::Vector3d point2 = Eigen::Vector3d::Zero();  // in link2's frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();   // in link1's frame
};

// <actuator> (project extension): a geared motor driving one joint.
struct Actuator {
  std::string name;
  std::string joint;
  double gear_ratio = 1;          // joint torque = gear_ratio x motor torque
  double rotor_inertia = 0;       // kg m^2 at the motor; reflected = N^2 x this
  double motor_torque_limit = 0;  // N m at the motor
};

// <contact> (project extension): a sphere on a link that touches the terrain.
struct ContactSphere {
  std::string name;
  std::string link;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // in the link frame
  double radius = 0;
};

// Links are listed root first and joints parents before children (a
// depth-first walk of the tree in file order), so one pass over `joints`
// computes forward kinematics.
struct RobotDescription {
  std::string name;
  std::string source_file;
  std::string root_link;
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::vector<LoopClosure> loops;
  std::vector<Actuator> actuators;
  std::vector<ContactSphere> contacts;
  // What loaded but deserves a word, one message each, e.g. a visual mesh
  // that was not found (naming the link and the file).
  std::vector<std::string> warnings;

  // Look-ups by name; each throws std::out_of_range naming what is missing.
  const Link& link(const std::string& name) const;
  const Joint& joint(const std::string& name) const;
  const Actuator& actuator(const std::string& name) const;
  const LoopClosure& loop(const std::string& name) const;
  const ContactSphere& contact(const std::string& name) const;
  // Index into `links` / `joints`; throws std::out_of_range like the above.
  std::size_t link_index(const std::string& name) const;
  std::size_t joint_index(const std::string& name) const;
  // The actuator driving `joint`, or nullptr if the joint is passive.
  const Actuator* actuator_for_joint(const std::string& joint) const;
  // The joint whose child is `link`, or nullopt for the root.
  std::optional<std::size_t> parent_joint_index(const std::string& link) const;
  double total_mass() const;
};

}  // namespace marlo::plants
