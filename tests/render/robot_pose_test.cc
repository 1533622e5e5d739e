#include "render/robot_pose.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plants/model/marlo_kinematics.h"
#include "plants/model/urdf_loader.h"

namespace marlo::render {
namespace {

TEST(RobotPoseTest, PlacesMarloFeetWhereTheClosedFormSays) {
  const plants::RobotDescription robot = plants::LoadRobotDescription(
      std::filesystem::path(MARLO_SOURCE_DIR) / plants::kMarloUrdfRelativePath);
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
  torso.translation() = Eigen::Vector3d(2, 0.5, 0.95);
  torso.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const MotorAngles motors = {0.2, 1.4, -0.05, -0.3, 0.9, 0.02};
  const auto poses = MarloLinkPosesInWorld(robot, torso, motors);
  ASSERT_EQ(poses.size(), robot.links.size());
  EXPECT_TRUE(poses.at("torso").isApprox(torso));
  for (const auto side : {plants::Side::kRight, plants::Side::kLeft}) {
    const bool right = side == plants::Side::kRight;
    const plants::MarloLegAngles leg{motors[right ? 0 : 3], motors[right ? 1 : 4],
                                     motors[right ? 2 : 5]};
    const Eigen::Vector3d expected_foot = torso * plants::FootInTorso(side, leg);
    // The foot is the lower leg's end, 0.5 m down its local z axis.
    const Eigen::Vector3d foot =
        poses.at(plants::MarloLeg(side).lower_leg_link) * Eigen::Vector3d(0, 0, -0.5);
    EXPECT_TRUE(foot.isApprox(expected_foot, 1e-9))
        << foot.transpose() << " vs " << expected_foot.transpose();
  }
}

TEST(RobotPoseTest, RejectsNonFiniteMotorAnglesByName) {
  const plants::RobotDescription robot = plants::LoadRobotDescription(
      std::filesystem::path(MARLO_SOURCE_DIR) / plants::kMarloUrdfRelativePath);
  MotorAngles motors{};
  motors[4] = std::nan("");
  EXPECT_THAT(
      [&] { MarloLinkPosesInWorld(robot, Eigen::Isometry3d::Identity(), motors); },
      ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("left_motor_b")));
}

}  // namespace
}  // namespace marlo::render
