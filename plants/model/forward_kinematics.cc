#include "plants/model/forward_kinematics.h"

#include <cmath>
#include <stdexcept>

namespace marlo::plants {
namespace {

bool HasOneCoordinate(Joint::Type type) {
  return type == Joint::Type::kRevolute || type == Joint::Type::kContinuous ||
         type == Joint::Type::kPrismatic;
}

void CheckPoseCount(const RobotDescription& robot, const std::vector<Eigen::Isometry3d>& poses) {
  if (poses.size() != robot.links.size()) {
    throw std::invalid_argument("robot '" + robot.name + "': expected " +
                                std::to_string(robot.links.size()) + " link poses, found " +
                                std::to_string(poses.size()));
  }
}

}  // namespace

Eigen::Isometry3d JointMotion(const Joint& joint, double q) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case Joint::Type::kRevolute:
    case Joint::Type::kContinuous:
      motion.linear() = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
      break;
    case Joint::Type::kPrismatic:
      motion.translation() = q * joint.axis;
      break;
    case Joint::Type::kFixed:
    case Joint::Type::kFloating:
    case Joint::Type::kPlanar:
      break;
  }
  return motion;
}

std::vector<Eigen::Isometry3d> LinkPosesInRoot(const RobotDescription& robot,
                                               const JointAngles& joint_angles) {
  for (const auto& [name, q] : joint_angles) {
    bool found = false;
    for (const Joint& joint : robot.joints) {
      if (joint.name != name) continue;
      found = true;
      if (!HasOneCoordinate(joint.type)) {
        throw std::invalid_argument("robot '" + robot.name + "': joint '" + name +
                                    "' has no single coordinate (fixed, floating or planar); "
                                    "it cannot take an angle");
      }
    }
    if (!found) {
      throw std::invalid_argument("robot '" + robot.name + "' has no joint named '" + name + "'");
    }
    if (!std::isfinite(q)) {
      throw std::invalid_argument("robot '" + robot.name + "': joint '" + name +
                                  "': expected a finite angle, found " + std::to_string(q));
    }
  }
  std::vector<Eigen::Isometry3d> poses(robot.links.size(), Eigen::Isometry3d::Identity());
  std::vector<bool> placed(robot.links.size(), false);
  placed[robot.link_index(robot.root_link)] = true;
  // Joints come parents first (RobotDescription's ordering), so one pass does.
  for (const Joint& joint : robot.joints) {
    const std::size_t parent = robot.link_index(joint.parent);
    const std::size_t child = robot.link_index(joint.child);
    if (!placed[parent]) {
      throw std::logic_error("robot '" + robot.name + "': joint '" + joint.name +
                             "' comes before the joint that places its parent '" + joint.parent +
                             "'; the description is not in tree order");
    }
    const auto it = joint_angles.find(joint.name);
    const double q = it == joint_angles.end() ? 0.0 : it->second;
    poses[child] = poses[parent] * joint.origin * JointMotion(joint, q);
    placed[child] = true;
  }
  return poses;
}

Eigen::Vector3d ContactCenterInRoot(const RobotDescription& robot,
                                    const std::vector<Eigen::Isometry3d>& link_poses,
                                    const ContactSphere& contact) {
  CheckPoseCount(robot, link_poses);
  return link_poses[robot.link_index(contact.link)] * contact.center;
}

Eigen::Vector3d LoopClosureGap(const RobotDescription& robot,
                               const std::vector<Eigen::Isometry3d>& link_poses,
                               const LoopClosure& loop) {
  CheckPoseCount(robot, link_poses);
  return link_poses[robot.link_index(loop.link2)] * loop.point2 -
         link_poses[robot.link_index(loop.link1)] * loop.point1;
}

Eigen::Vector3d CenterOfMassInRoot(const RobotDescription& robot,
                                   const std::vector<Eigen::Isometry3d>& link_poses) {
  CheckPoseCount(robot, link_poses);
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  double mass = 0;
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const Inertial& inertial = robot.links[i].inertial;
    weighted += inertial.mass * (link_poses[i] * inertial.com);
    mass += inertial.mass;
  }
  if (mass <= 0) {
    throw std::invalid_argument("robot '" + robot.name + "' has no mass: no centre of mass");
  }
  return weighted / mass;
}

}  // namespace marlo::plants
