#pragma once
// Which rigid bodies a RobotDescription becomes, engine-free: both multibody
// builders (plants/simbody's, plants/tree's) start from this, so both engines
// simulate the same bodies.
//
// - Links joined by fixed joints, or by joints in MultibodyOptions::
//   locked_joints, are one body, whose frame is its first link's ("owner").
// - Each body's mass properties are its links' summed in the body frame
//   (each link's inertia about its centre of mass rotated into the body axes
//   and shifted to the body origin).
// - The rotor of a geared actuator (rotor_inertia > 0, MultibodyOptions::
//   rotor_inertia) is a body of its own spinning on its housing (the joint's
//   parent body) about the joint axis, so its kinetic energy is exactly
//   1/2 J (w_housing . axis + N qdot)^2. The URDF's housing link includes its
//   motors, so the rotor's axial inertia and a token mass (kRotorMass, at the
//   axis: moving mass along a line the housing carries changes neither
//   energy) are taken out of the housing (not out of a welded root: that is
//   the world). No rotor on a locked joint.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "plants/model/multibody_options.h"
#include "plants/model/robot_description.h"

namespace marlo::plants {

inline constexpr double kRotorMass = 1e-3;  // kg, a rotor body's token mass

// Mass, first moment (m c) and inertia about the body origin, body axes.
struct BodyMassProperties {
  double mass = 0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();

  // A part of mass m, centre c and central inertia I_c (body axes).
  void Add(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I_c);
  void Remove(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I_c);
  Eigen::Vector3d center_of_mass() const;
  // Positive mass and a central inertia whose principal moments are positive
  // and obey the triangle inequality.
  bool IsPhysical() const;
};

// A rotor of axial inertia J about the unit `axis` as a disk (transverse J/2).
Eigen::Matrix3d RotorInertia(double J, const Eigen::Vector3d& axis);

struct BodyGrouping {
  struct Group {
    std::string owner;                                       // the body's first link
    Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();  // link frame in the body
  };
  struct Rotor {
    const Actuator* actuator = nullptr;
    const Joint* joint = nullptr;
    std::string housing;  // owner link of the body it spins on
    // The joint frame (its axis `joint->axis`) in the housing body.
    Eigen::Isometry3d X_HJ = Eigen::Isometry3d::Identity();
  };
  std::map<std::string, Group> group_of;              // every link
  std::map<std::string, BodyMassProperties> mass_of;  // every owner, rotors carved out
  std::vector<Rotor> rotors;                          // in actuator order
  std::set<std::string> locked;

  // Not fixed and not locked: the joint keeps its mobility.
  bool IsMobile(const Joint& joint) const;
};

// Throws std::invalid_argument naming the element: a locked joint the robot
// does not have, joints out of tree order, a link not connected to the root,
// a floating or planar joint below the root (not locked), a rotor on a joint
// that is not revolute, a rotor larger than its housing.
BodyGrouping GroupBodies(const RobotDescription& robot, const MultibodyOptions& options);

}  // namespace marlo::plants
