#pragma once
// From what a log or the plant knows (torso pose, six motor angles) to what
// the renderer draws (the world pose of every link), through MARLO's tree
// joint angles with the four-bar loops closed (plants/model/marlo_kinematics.h)
// and the generic forward kinematics.

#include <Eigen/Geometry>
#include <array>
#include <map>
#include <optional>
#include <string>

#include "plants/model/robot_description.h"
#include "render/scene_frame.h"

namespace marlo::render {

// Motor angles in the order of systems/messages/marlo_messages.h: right A,
// right B, right hip, left A, left B, left hip (rad, joint side).
using MotorAngles = std::array<double, 6>;

// World pose of every link of `robot` (MARLO's link and joint names) with the
// root link (the torso) at `torso_pose`. Throws std::invalid_argument for a
// non-finite input or a robot that lacks MARLO's joints (naming the joint).
std::map<std::string, Eigen::Isometry3d> MarloLinkPosesInWorld(
    const plants::RobotDescription& robot, const Eigen::Isometry3d& torso_pose,
    const MotorAngles& motor_angles);

// A whole frame for the renderer.
SceneFrame MakeMarloSceneFrame(const plants::RobotDescription& robot, double time,
                               const Eigen::Isometry3d& torso_pose, const MotorAngles& motor_angles,
                               std::optional<double> commanded_speed = std::nullopt,
                               std::optional<double> measured_speed = std::nullopt);

}  // namespace marlo::render
