#pragma once
// Forward kinematics over any RobotDescription, no physics engine involved:
// the renderer, the tests and gait design use it to place links, feet and
// loop-closure points for given joint angles.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "plants/model/robot_description.h"

namespace marlo::plants {

// Joint angles (rad) or displacements (m) by joint name.
using JointAngles = std::map<std::string, double>;

// The motion a one-coordinate joint adds on top of its origin: a rotation by
// `q` about the axis (revolute, continuous), a translation by `q` along it
// (prismatic), nothing for fixed joints. Floating and planar joints have more
// than one coordinate and are taken at their zero (identity) here.
Eigen::Isometry3d JointMotion(const Joint& joint, double q);

// Pose of every link frame in the root link's frame, indexed like
// robot.links. Joints missing from `joint_angles` are taken at zero (so a
// renderer can give only what it knows); a name in `joint_angles` that is not
// a one-coordinate joint of the robot throws std::invalid_argument (a typo
// would otherwise pass silently); a non-finite angle throws too.
std::vector<Eigen::Isometry3d> LinkPosesInRoot(const RobotDescription& robot,
                                               const JointAngles& joint_angles);

// The centre of a contact sphere in the root frame, from LinkPosesInRoot's poses.
Eigen::Vector3d ContactCenterInRoot(const RobotDescription& robot,
                                    const std::vector<Eigen::Isometry3d>& link_poses,
                                    const ContactSphere& contact);

// point2 - point1 of a loop closure in the root frame: zero when the loop is closed.
Eigen::Vector3d LoopClosureGap(const RobotDescription& robot,
                               const std::vector<Eigen::Isometry3d>& link_poses,
                               const LoopClosure& loop);

// The whole robot's centre of mass in the root frame.
Eigen::Vector3d CenterOfMassInRoot(const RobotDescription& robot,
                                   const std::vector<Eigen::Isometry3d>& link_poses);

}  // namespace marlo::plants
