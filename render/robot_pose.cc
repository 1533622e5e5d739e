#include "render/robot_pose.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "plants/model/forward_kinematics.h"
#include "plants/model/marlo_kinematics.h"
#include "systems/messages/marlo_messages.h"

namespace marlo::render {

std::map<std::string, Eigen::Isometry3d> MarloLinkPosesInWorld(
    const plants::RobotDescription& robot, const Eigen::Isometry3d& torso_pose,
    const MotorAngles& motor_angles) {
  if (!torso_pose.matrix().allFinite()) {
    throw std::invalid_argument("MarloLinkPosesInWorld: the torso pose is not finite");
  }
  for (int i = 0; i < systems::kNumMotors; ++i) {
    if (!std::isfinite(motor_angles[i])) {
      throw std::invalid_argument("MarloLinkPosesInWorld: motor angle " +
                                  std::string(systems::kMotorNames[i]) + " is " +
                                  std::to_string(motor_angles[i]) + ", expected a finite number");
    }
  }
  if (robot.root_link != plants::kMarloTorsoLink) {
    throw std::invalid_argument("MarloLinkPosesInWorld: robot '" + robot.name + "' (" +
                                robot.source_file + ") has root link '" + robot.root_link +
                                "', expected '" + plants::kMarloTorsoLink + "'");
  }
  using systems::MotorIndex;
  const plants::MarloLegAngles right{motor_angles[MotorIndex::kRightMotorA],
                                     motor_angles[MotorIndex::kRightMotorB],
                                     motor_angles[MotorIndex::kRightHip]};
  const plants::MarloLegAngles left{motor_angles[MotorIndex::kLeftMotorA],
                                    motor_angles[MotorIndex::kLeftMotorB],
                                    motor_angles[MotorIndex::kLeftHip]};
  const std::vector<Eigen::Isometry3d> in_root =
      plants::LinkPosesInRoot(robot, plants::TreeJointAngles(left, right));
  std::map<std::string, Eigen::Isometry3d> in_world;
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    in_world.emplace(robot.links[i].name, torso_pose * in_root[i]);
  }
  return in_world;
}

SceneFrame MakeMarloSceneFrame(const plants::RobotDescription& robot, double time,
                               const Eigen::Isometry3d& torso_pose, const MotorAngles& motor_angles,
                               std::optional<double> commanded_speed,
                               std::optional<double> measured_speed) {
  SceneFrame frame;
  frame.time = time;
  frame.torso_pose = torso_pose;
  frame.link_poses = MarloLinkPosesInWorld(robot, torso_pose, motor_angles);
  frame.commanded_speed = commanded_speed;
  frame.measured_speed = measured_speed;
  return frame;
}

}  // namespace marlo::render
