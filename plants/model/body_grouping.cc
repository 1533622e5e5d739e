#include "plants/model/body_grouping.h"

#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace marlo::plants {
namespace {

std::string Where(const RobotDescription& robot) {
  return "robot '" + robot.name + "' (" + robot.source_file + ")";
}

}  // namespace

void BodyMassProperties::Add(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I_c) {
  // Parallel axis: I_o = I_c + m (|c|^2 1 - c c^T).
  inertia += I_c + m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  mass += m;
  first_moment += m * c;
}

void BodyMassProperties::Remove(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I_c) {
  Add(-m, c, -I_c);
}

Eigen::Vector3d BodyMassProperties::center_of_mass() const {
  return mass > 0 ? Eigen::Vector3d(first_moment / mass) : Eigen::Vector3d::Zero();
}

bool BodyMassProperties::IsPhysical() const {
  if (!(mass > 0)) return false;
  const Eigen::Vector3d c = first_moment / mass;
  const Eigen::Matrix3d central =
      inertia - mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  const Eigen::Vector3d p =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>((central + central.transpose()) / 2)
          .eigenvalues();
  return p.minCoeff() > 0 && p[0] + p[1] >= p[2] && p[1] + p[2] >= p[0] && p[0] + p[2] >= p[1];
}

Eigen::Matrix3d RotorInertia(double J, const Eigen::Vector3d& axis) {
  return J / 2 * (Eigen::Matrix3d::Identity() - axis * axis.transpose()) +
         J * axis * axis.transpose();
}

bool BodyGrouping::IsMobile(const Joint& joint) const {
  return joint.type != Joint::Type::kFixed && locked.count(joint.name) == 0;
}

BodyGrouping GroupBodies(const RobotDescription& robot, const MultibodyOptions& options) {
  BodyGrouping g;
  for (const std::string& name : options.locked_joints) {
    bool found = false;
    for (const Joint& j : robot.joints) found = found || j.name == name;
    if (!found)
      throw std::invalid_argument("MultibodyOptions::locked_joints names joint '" + name +
                                  "', which " + Where(robot) + " does not have");
    g.locked.insert(name);
  }
  g.group_of[robot.root_link] = {robot.root_link, Eigen::Isometry3d::Identity()};
  for (const Joint& joint : robot.joints) {
    const auto parent = g.group_of.find(joint.parent);
    if (parent == g.group_of.end())
      throw std::invalid_argument(Where(robot) + ": joint '" + joint.name + "' has parent '" +
                                  joint.parent +
                                  "' listed after it (joints must be in tree order)");
    // Both engines set and report a joint by one coordinate (the root's
    // mobility is RootMobility's, not a joint's), so a multi-dof joint below
    // the root has no way in: refused rather than half set.
    if (g.IsMobile(joint) &&
        (joint.type == Joint::Type::kFloating || joint.type == Joint::Type::kPlanar))
      throw std::invalid_argument(
          Where(robot) + ": joint '" + joint.name + "' is " +
          (joint.type == Joint::Type::kFloating ? "floating" : "planar") +
          ", below the root link: the engines support a multi-dof mobility only as the root's "
          "(MultibodyOptions::root); make it fixed, lock it, or make its child the root");
    g.group_of[joint.child] =
        g.IsMobile(joint)
            ? BodyGrouping::Group{joint.child, Eigen::Isometry3d::Identity()}
            : BodyGrouping::Group{parent->second.owner, parent->second.X_BL * joint.origin};
  }
  for (const Link& link : robot.links) {
    const auto group = g.group_of.find(link.name);
    if (group == g.group_of.end())
      throw std::invalid_argument(Where(robot) + ": link '" + link.name +
                                  "' is not connected to the root '" + robot.root_link + "'");
    BodyMassProperties& body = g.mass_of[group->second.owner];
    if (link.inertial.mass <= 0) continue;
    const Eigen::Matrix3d R = group->second.X_BL.linear();
    body.Add(link.inertial.mass, group->second.X_BL * link.inertial.com,
             R * link.inertial.inertia_about_com * R.transpose());
  }
  for (const Actuator& actuator : robot.actuators) {
    if (!options.rotor_inertia || actuator.rotor_inertia <= 0) continue;
    const Joint& joint = robot.joint(actuator.joint);
    if (g.locked.count(joint.name)) continue;  // a locked joint's rotor does not spin
    if (joint.type != Joint::Type::kRevolute && joint.type != Joint::Type::kContinuous)
      throw std::invalid_argument(Where(robot) + ": actuator '" + actuator.name +
                                  "' has a rotor inertia but drives joint '" + joint.name +
                                  "', which is not revolute");
    const BodyGrouping::Group& housing = g.group_of[joint.parent];
    const Eigen::Isometry3d X_HJ = housing.X_BL * joint.origin;
    g.rotors.push_back({&actuator, &joint, housing.owner, X_HJ});
    // A welded root is the world: nothing to carve out of it.
    if (housing.owner == robot.root_link && options.root == RootMobility::kWelded) continue;
    BodyMassProperties& body = g.mass_of[housing.owner];
    body.Remove(kRotorMass, X_HJ.translation(),
                RotorInertia(actuator.rotor_inertia, (X_HJ.linear() * joint.axis).normalized()));
    if (!body.IsPhysical())
      throw std::invalid_argument(Where(robot) + ": the rotor of actuator '" + actuator.name +
                                  "' (inertia " + std::to_string(actuator.rotor_inertia) +
                                  " kg m^2) is larger than its housing link '" + housing.owner +
                                  "' can contain");
  }
  return g;
}

}  // namespace marlo::plants
