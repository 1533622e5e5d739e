#include "plants/model/forward_kinematics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "plants/model/urdf_loader.h"

namespace marlo::plants {
namespace {

using ::testing::HasSubstr;

const RobotDescription& Pendulum() {
  static const RobotDescription robot =
      LoadRobotDescription(std::string(MARLO_SOURCE_DIR) + "/models/test/double_pendulum.urdf");
  return robot;
}

// Direction of a rod at angle q about +y from straight down.
Eigen::Vector3d Down(double q) { return {-std::sin(q), 0, -std::cos(q)}; }

TEST(ForwardKinematicsTest, DoublePendulumTipAndCentreOfMassMatchClosedForm) {
  const RobotDescription& robot = Pendulum();
  for (const auto& [q1, q2] : {std::pair{0.0, 0.0}, std::pair{0.4, -1.3}, std::pair{-2.0, 2.9}}) {
    const auto poses = LinkPosesInRoot(robot, {{"shoulder", q1}, {"elbow", q2}});
    const Eigen::Vector3d tip = ContactCenterInRoot(robot, poses, robot.contact("tip"));
    const Eigen::Vector3d expected_tip = Down(q1) + 0.8 * Down(q1 + q2);
    EXPECT_LT((tip - expected_tip).norm(), 1e-14) << q1 << " " << q2;
    // Rod centres at their middles; masses 1 and 0.5.
    const Eigen::Vector3d expected_com =
        (1.0 * 0.5 * Down(q1) + 0.5 * (Down(q1) + 0.4 * Down(q1 + q2))) / 1.5;
    EXPECT_LT((CenterOfMassInRoot(robot, poses) - expected_com).norm(), 1e-14);
    // The lower rod's frame turns by q1 + q2 about y.
    const Eigen::Matrix3d lower = poses[robot.link_index("lower")].linear();
    EXPECT_LT(
        (lower - Eigen::AngleAxisd(q1 + q2, Eigen::Vector3d::UnitY()).toRotationMatrix()).norm(),
        1e-14);
  }
}

TEST(ForwardKinematicsTest, MissingJointsAreZero) {
  const RobotDescription& robot = Pendulum();
  const auto poses = LinkPosesInRoot(robot, {{"elbow", 0.5}});
  const Eigen::Vector3d tip = ContactCenterInRoot(robot, poses, robot.contact("tip"));
  EXPECT_LT((tip - (Down(0) + 0.8 * Down(0.5))).norm(), 1e-14);
}

TEST(ForwardKinematicsTest, UnknownJointOrNonFiniteAngleThrows) {
  const RobotDescription& robot = Pendulum();
  try {
    LinkPosesInRoot(robot, {{"wrist", 0.1}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("robot 'double_pendulum' has no joint named 'wrist'"));
  }
  try {
    LinkPosesInRoot(robot, {{"elbow", std::numeric_limits<double>::quiet_NaN()}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("joint 'elbow': expected a finite angle"));
  }
}

TEST(ForwardKinematicsTest, JointMotionPerType) {
  Joint joint;
  joint.axis = Eigen::Vector3d(0, 0, 1);
  joint.type = Joint::Type::kPrismatic;
  EXPECT_TRUE(JointMotion(joint, 0.3).translation().isApprox(Eigen::Vector3d(0, 0, 0.3)));
  joint.type = Joint::Type::kRevolute;
  EXPECT_TRUE(JointMotion(joint, 0.3)
                  .linear()
                  .isApprox(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
  joint.type = Joint::Type::kFixed;
  EXPECT_TRUE(JointMotion(joint, 0.3).matrix().isApprox(Eigen::Matrix4d::Identity()));
}

TEST(ForwardKinematicsTest, WrongPoseCountThrows) {
  const RobotDescription& robot = Pendulum();
  EXPECT_THROW(CenterOfMassInRoot(robot, {}), std::invalid_argument);
}

}  // namespace
}  // namespace marlo::plants
