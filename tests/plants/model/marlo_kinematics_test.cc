#include "plants/model/marlo_kinematics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "plants/model/forward_kinematics.h"
#include "plants/model/urdf_loader.h"

namespace marlo::plants {
namespace {

using ::testing::HasSubstr;

const RobotDescription& Marlo() {
  static const RobotDescription robot =
      LoadRobotDescription(std::string(MARLO_SOURCE_DIR) + "/" + kMarloUrdfRelativePath);
  return robot;
}

double Degrees(double d) { return d * std::numbers::pi / 180; }

// Random angles within the mechanical ranges (knee 25.5..160 deg, motors
// within their limits), seeded: the same cases on every run.
class RandomLegs {
 public:
  explicit RandomLegs(unsigned seed) : generator_(seed) {}
  MarloLegAngles Next(Side side) {
    std::uniform_real_distribution<double> knee(Degrees(25.5), Degrees(160));
    std::uniform_real_distribution<double> direction(-0.8, 0.8);
    std::uniform_real_distribution<double> hip(-0.13, 0.13);
    const double k = knee(generator_), d = direction(generator_);
    const double h = hip(generator_) + (side == Side::kRight ? -0.07 : 0.07);
    return {d - k / 2, d + k / 2, h};
  }

 private:
  std::mt19937 generator_;
};

TEST(MarloKinematicsTest, LegLengthAndDirectionThroughTheUrdfMatchTheClosedForm) {
  const RobotDescription& robot = Marlo();
  RandomLegs random(7);
  for (int i = 0; i < 200; ++i) {
    const MarloLegAngles left = random.Next(Side::kLeft), right = random.Next(Side::kRight);
    const auto poses = LinkPosesInRoot(robot, TreeJointAngles(left, right));
    for (const auto& [side, leg] : {std::pair{Side::kLeft, left}, std::pair{Side::kRight, right}}) {
      const MarloLegNames& n = MarloLeg(side);
      const Eigen::Vector3d foot = ContactCenterInRoot(robot, poses, robot.contact(n.foot_contact));
      // The shin's frame sits at the hip hinge; express the leg in hip axes.
      const Eigen::Isometry3d& hip = poses[robot.link_index(n.hip_link)];
      const Eigen::Vector3d hinge = poses[robot.link_index(n.shin_link)].translation();
      const Eigen::Vector3d hinge_to_foot = hip.linear().transpose() * (foot - hinge);
      const double knee = leg.motor_b - leg.motor_a;
      // 0.5 m segments: length cos(q_KA / 2) x 1 m, direction q_LA.
      EXPECT_NEAR(hinge_to_foot.norm(), std::cos(knee / 2) * 1.0, 1e-12);
      EXPECT_NEAR(std::atan2(-hinge_to_foot.x(), -hinge_to_foot.z()),
                  (leg.motor_a + leg.motor_b) / 2, 1e-12);
      EXPECT_NEAR(hinge_to_foot.y(), 0, 1e-12);
      // Closed forms.
      EXPECT_NEAR(LegLength(leg.motor_a, leg.motor_b), std::cos(knee / 2), 1e-12);
      EXPECT_NEAR(LegDirection(leg.motor_a, leg.motor_b), (leg.motor_a + leg.motor_b) / 2, 1e-12);
      EXPECT_LT((FootInTorso(side, leg) - foot).norm(), 1e-12);
      EXPECT_LT((HipHingeInTorso(side, leg.hip) - hinge).norm(), 1e-12);
    }
  }
}

TEST(MarloKinematicsTest, TreeJointAnglesCloseTheLoops) {
  const RobotDescription& robot = Marlo();
  RandomLegs random(11);
  double worst = 0;
  for (int i = 0; i < 200; ++i) {
    const auto poses = LinkPosesInRoot(
        robot, TreeJointAngles(random.Next(Side::kLeft), random.Next(Side::kRight)));
    for (const LoopClosure& loop : robot.loops) {
      worst = std::max(worst, LoopClosureGap(robot, poses, loop).norm());
    }
  }
  EXPECT_LT(worst, 1e-12);
  // And the parallelogram really is one: open it and the gap appears.
  auto angles = TreeJointAngles({-0.3, 0.4, 0}, {-0.3, 0.4, 0});
  angles[kMarloLeftLeg.four_bar_hinge_joint] += 0.1;
  const auto poses = LinkPosesInRoot(robot, angles);
  EXPECT_GT(LoopClosureGap(robot, poses, robot.loop(kMarloLeftLeg.four_bar_loop)).norm(), 0.01);
}

TEST(MarloKinematicsTest, TreeJointAnglesNameEveryTreeJoint) {
  const auto angles = TreeJointAngles({0.1, 0.5, 0.05}, {-0.2, 0.3, -0.04});
  EXPECT_EQ(angles.size(), Marlo().joints.size());
  for (const Joint& joint : Marlo().joints) EXPECT_TRUE(angles.count(joint.name)) << joint.name;
  EXPECT_DOUBLE_EQ(angles.at("left_four_bar_hinge"), 0.4);
  EXPECT_DOUBLE_EQ(angles.at("left_lower_leg_hinge"), -0.4);
  const MarloLegAngles right = LegAnglesFromTree(angles, Side::kRight);
  EXPECT_EQ(right.motor_a, -0.2);
  EXPECT_EQ(right.motor_b, 0.3);
  EXPECT_EQ(right.hip, -0.04);
  EXPECT_THROW(LegAnglesFromTree({}, Side::kLeft), std::out_of_range);
}

TEST(MarloKinematicsTest, InversesRoundTrip) {
  RandomLegs random(3);
  for (int i = 0; i < 200; ++i) {
    for (Side side : {Side::kLeft, Side::kRight}) {
      const MarloLegAngles leg = random.Next(side);
      const MarloMotorAngles from_leg = MotorAnglesFromLeg(LegLength(leg.motor_a, leg.motor_b),
                                                           LegDirection(leg.motor_a, leg.motor_b));
      EXPECT_NEAR(from_leg.motor_a, leg.motor_a, 1e-9);
      EXPECT_NEAR(from_leg.motor_b, leg.motor_b, 1e-9);
      const MarloMotorAngles from_foot =
          MotorAnglesFromFoot(FootRelativeToHipHinge(leg.motor_a, leg.motor_b));
      EXPECT_NEAR(from_foot.motor_a, leg.motor_a, 1e-9);
      EXPECT_NEAR(from_foot.motor_b, leg.motor_b, 1e-9);
      const MarloLegAngles back = LegAnglesFromFootInTorso(side, FootInTorso(side, leg));
      EXPECT_NEAR(back.hip, leg.hip, 1e-9);
      EXPECT_NEAR(back.motor_a, leg.motor_a, 1e-9);
      EXPECT_NEAR(back.motor_b, leg.motor_b, 1e-9);
    }
  }
}

TEST(MarloKinematicsTest, InverseWithUnequalSegments) {
  const MarloLegGeometry geometry{0.4, 0.45, 0.55, 0.2};
  const MarloLegAngles leg{-0.4, 0.6, 0};
  const Eigen::Vector3d foot = FootRelativeToHipHinge(leg.motor_a, leg.motor_b, geometry);
  const MarloMotorAngles back = MotorAnglesFromFoot(foot, geometry);
  EXPECT_NEAR(back.motor_a, leg.motor_a, 1e-12);
  EXPECT_NEAR(back.motor_b, leg.motor_b, 1e-12);
}

TEST(MarloKinematicsTest, StraightLegIsReachable) {
  const MarloMotorAngles motors = MotorAnglesFromLeg(1.0, 0.2);
  EXPECT_NEAR(motors.motor_a, 0.2, 1e-6);
  EXPECT_NEAR(motors.motor_b, 0.2, 1e-6);
}

TEST(MarloKinematicsTest, BadInputThrowsWithAReason) {
  try {
    MotorAnglesFromLeg(1.2, 0);
    FAIL() << "no exception";
  } catch (const std::domain_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("leg length 1.2 m is out of reach"));
    EXPECT_THAT(e.what(), HasSubstr("<= 1 m"));
  }
  EXPECT_THROW(MotorAnglesFromLeg(std::numeric_limits<double>::quiet_NaN(), 0),
               std::invalid_argument);
  EXPECT_THROW(MotorAnglesFromFoot({0, 0.1, -0.9}), std::domain_error);
  try {
    LegAnglesFromFootInTorso(Side::kLeft, {0, 0.05, -0.1});
    FAIL() << "no exception";
  } catch (const std::domain_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("closer to the hip abduction axis"));
  }
}

TEST(MarloKinematicsTest, GeometryCheckRejectsOtherRobots) {
  const RobotDescription pendulum =
      LoadRobotDescription(std::string(MARLO_SOURCE_DIR) + "/models/test/double_pendulum.urdf");
  EXPECT_THROW(MarloLegGeometryFrom(pendulum), std::out_of_range);
  RobotDescription changed = Marlo();
  for (LoopClosure& loop : changed.loops) loop.point1.z() = -0.45;
  try {
    MarloLegGeometryFrom(changed);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("point 1 of loop 'right_four_bar_loop'"));
    EXPECT_THAT(e.what(), HasSubstr("as long as B"));
    // The message names the URDF the description came from.
    EXPECT_THAT(e.what(), ::testing::StartsWith(changed.source_file +
                                                ": not MARLO's leg geometry: point 1 of loop"));
  }
}

}  // namespace
}  // namespace marlo::plants
