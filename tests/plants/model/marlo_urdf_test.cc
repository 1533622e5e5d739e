// The shipped MARLO model against the published numbers it was written from
// (docs/model.md, the [L] column of the parameter table, converted to x
// forward, y left, z up).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plants/model/forward_kinematics.h"
#include "plants/model/marlo_kinematics.h"
#include "plants/model/urdf_loader.h"

namespace marlo::plants {
namespace {

const RobotDescription& Marlo() {
  static const RobotDescription robot =
      LoadRobotDescription(std::string(MARLO_SOURCE_DIR) + "/" + kMarloUrdfRelativePath);
  return robot;
}

double Degrees(double d) { return d * std::numbers::pi / 180; }

TEST(MarloUrdfTest, HasTheTreeLoopsActuatorsAndFeet) {
  const RobotDescription& robot = Marlo();
  EXPECT_EQ(robot.name, "marlo");
  EXPECT_EQ(robot.root_link, kMarloTorsoLink);
  EXPECT_EQ(robot.links.size(), 11u);
  EXPECT_EQ(robot.joints.size(), 10u);
  EXPECT_EQ(robot.loops.size(), 2u);
  EXPECT_EQ(robot.actuators.size(), 6u);
  EXPECT_EQ(robot.contacts.size(), 2u);
  for (Side side : {Side::kLeft, Side::kRight}) {
    const MarloLegNames& n = MarloLeg(side);
    EXPECT_EQ(robot.actuator(n.hip_actuator).joint, n.hip_abduction_joint);
    EXPECT_EQ(robot.actuator(n.motor_a_actuator).joint, n.motor_a_joint);
    EXPECT_EQ(robot.actuator(n.motor_b_actuator).joint, n.motor_b_joint);
    EXPECT_EQ(robot.contact(n.foot_contact).link, n.lower_leg_link);
    EXPECT_DOUBLE_EQ(robot.contact(n.foot_contact).radius, 0.02);
    EXPECT_EQ(robot.actuator_for_joint(n.four_bar_hinge_joint), nullptr);
    for (const char* link :
         {n.hip_link, n.shin_link, n.thigh_link, n.four_bar_link, n.lower_leg_link}) {
      EXPECT_TRUE(robot.link(link).has_inertial) << link;
      EXPECT_FALSE(robot.link(link).visuals.empty()) << link;
    }
  }
}

TEST(MarloUrdfTest, GeometryIsTheParallelogramOfThePaper) {
  const MarloLegGeometry geometry = MarloLegGeometryFrom(Marlo());
  EXPECT_DOUBLE_EQ(geometry.shin_length, 0.4);
  EXPECT_DOUBLE_EQ(geometry.thigh_length, 0.5);
  EXPECT_DOUBLE_EQ(geometry.lower_leg_length, 0.5);
  EXPECT_DOUBLE_EQ(geometry.leg_plane_offset, 0.1831);
}

TEST(MarloUrdfTest, TotalMassAndCentreOfMassAreTheSumsOfThePublishedNumbers) {
  struct Part {
    double mass;
    Eigen::Vector3d frame;  // link frame origin in the torso at zero angles (right side)
    Eigen::Vector3d com;    // in the link frame (right side)
  };
  const Part torso{21.5, {0, 0, 0}, {-0.0018, 0, 0.4024}};
  const Part right[] = {
      {12.84085, {0, 0, 0}, {0.00025, -0.1834, 0.00678}},             // hip
      {0.7555, {0, -0.1831, 0}, {0.0157, 0.0045, -0.1822}},           // shin (A)
      {0.7671, {0, -0.1831, 0}, {-0.0253, -0.0062, -0.1435}},         // thigh (B)
      {0.6460, {0, -0.1831, -0.4}, {-0.0014, 0, -0.1137}},            // four-bar link
      {0.39465, {0, -0.1831, -0.5}, {-0.00017, -0.00002, -0.15203}},  // lower leg
  };
  double mass = torso.mass;
  Eigen::Vector3d moment = torso.mass * (torso.frame + torso.com);
  const Eigen::Vector3d mirror(1, -1, 1);
  for (const Part& p : right) {
    mass += 2 * p.mass;
    moment += p.mass * (p.frame + p.com);
    moment += p.mass * (p.frame + p.com).cwiseProduct(mirror);
  }
  EXPECT_NEAR(mass, 52.3082, 1e-12);
  EXPECT_NEAR(Marlo().total_mass(), mass, 1e-12);
  const auto poses = LinkPosesInRoot(Marlo(), {});
  const Eigen::Vector3d com = CenterOfMassInRoot(Marlo(), poses);
  EXPECT_LT((com - moment / mass).norm(), 1e-12);
  EXPECT_NEAR(com.y(), 0, 1e-15);  // the left side mirrors the right exactly
}

TEST(MarloUrdfTest, LeftInertiasMirrorTheRight) {
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1, -1, 1).asDiagonal();
  const RobotDescription& robot = Marlo();
  const MarloLegNames& r = kMarloRightLeg;
  const MarloLegNames& l = kMarloLeftLeg;
  const std::pair<const char*, const char*> pairs[] = {{r.hip_link, l.hip_link},
                                                       {r.shin_link, l.shin_link},
                                                       {r.thigh_link, l.thigh_link},
                                                       {r.four_bar_link, l.four_bar_link},
                                                       {r.lower_leg_link, l.lower_leg_link}};
  for (const auto& [right, left] : pairs) {
    const Inertial& a = robot.link(right).inertial;
    const Inertial& b = robot.link(left).inertial;
    EXPECT_EQ(a.mass, b.mass);
    EXPECT_LT((mirror * a.com - b.com).norm(), 1e-15) << left;
    EXPECT_LT((mirror * a.inertia_about_com * mirror - b.inertia_about_com).norm(), 1e-15) << left;
  }
}

TEST(MarloUrdfTest, InertiasAreTheConvertedPublishedOnes) {
  const RobotDescription& robot = Marlo();
  // [L]'s lateral axis (its x) is our y: the torso's pitch inertia is [L]'s ixx.
  const Eigen::Matrix3d torso = robot.link("torso").inertial.inertia_about_com;
  EXPECT_DOUBLE_EQ(torso(0, 0), 1.5226);
  EXPECT_DOUBLE_EQ(torso(1, 1), 2.0437);
  EXPECT_DOUBLE_EQ(torso(2, 2), 0.9154);
  // Right hip: [L] ixy -0.00489, ixz -0.01393, iyz 0.0030 become
  // ixy 0.00489, ixz 0.0030, iyz 0.01393.
  const Eigen::Matrix3d hip = robot.link(kMarloRightLeg.hip_link).inertial.inertia_about_com;
  EXPECT_DOUBLE_EQ(hip(0, 0), 0.11101);
  EXPECT_DOUBLE_EQ(hip(1, 1), 0.10791);
  EXPECT_DOUBLE_EQ(hip(0, 1), 0.00489);
  EXPECT_DOUBLE_EQ(hip(0, 2), 0.0030);
  EXPECT_DOUBLE_EQ(hip(1, 2), 0.01393);
  EXPECT_DOUBLE_EQ(hip(1, 0), hip(0, 1));
}

TEST(MarloUrdfTest, DriveTrainAndLimits) {
  const RobotDescription& robot = Marlo();
  for (Side side : {Side::kLeft, Side::kRight}) {
    const MarloLegNames& n = MarloLeg(side);
    for (const char* name : {n.motor_a_actuator, n.motor_b_actuator}) {
      const Actuator& motor = robot.actuator(name);
      EXPECT_DOUBLE_EQ(motor.gear_ratio, 50);
      EXPECT_NEAR(motor.gear_ratio * motor.gear_ratio * motor.rotor_inertia, 2.4, 1e-12);
      EXPECT_DOUBLE_EQ(motor.motor_torque_limit, 5);
      EXPECT_DOUBLE_EQ(robot.joint(motor.joint).effort,
                       motor.gear_ratio * motor.motor_torque_limit);
      EXPECT_DOUBLE_EQ(robot.joint(motor.joint).velocity, 7.88);
    }
    const Actuator& hip = robot.actuator(n.hip_actuator);
    EXPECT_DOUBLE_EQ(hip.gear_ratio, 26.7);
    EXPECT_NEAR(hip.gear_ratio * hip.gear_ratio * hip.rotor_inertia, 0.499, 1e-3);
    EXPECT_DOUBLE_EQ(robot.joint(hip.joint).effort, hip.gear_ratio * hip.motor_torque_limit);

    // Knee range 25.5 .. 160 deg on the passive hinges.
    const Joint& four_bar = robot.joint(n.four_bar_hinge_joint);
    EXPECT_NEAR(four_bar.lower, Degrees(25.5), 1e-8);
    EXPECT_NEAR(four_bar.upper, Degrees(160), 1e-8);
    const Joint& lower = robot.joint(n.lower_leg_hinge_joint);
    EXPECT_NEAR(lower.lower, -Degrees(160), 1e-8);
    EXPECT_NEAR(lower.upper, -Degrees(25.5), 1e-8);
    EXPECT_NEAR(robot.joint(n.motor_a_joint).lower, -Degrees(107.5), 1e-8);
    EXPECT_NEAR(robot.joint(n.motor_b_joint).upper, Degrees(107.5), 1e-8);
  }
  // Outward abduction (-0.28 rad right, +0.28 rad left) is the larger range.
  EXPECT_DOUBLE_EQ(robot.joint(kMarloRightLeg.hip_abduction_joint).lower, -0.28);
  EXPECT_DOUBLE_EQ(robot.joint(kMarloRightLeg.hip_abduction_joint).upper, 0.13);
  EXPECT_DOUBLE_EQ(robot.joint(kMarloLeftLeg.hip_abduction_joint).lower, -0.13);
  EXPECT_DOUBLE_EQ(robot.joint(kMarloLeftLeg.hip_abduction_joint).upper, 0.28);
}

TEST(MarloUrdfTest, NominalStandingPoseFitsTheLimits) {
  // Leg 0.9 m straight down: knee 2 acos(0.9) = 51.7 deg.
  const MarloMotorAngles motors = MotorAnglesFromLeg(0.9, 0.0);
  const RobotDescription& robot = Marlo();
  const auto angles =
      TreeJointAngles({motors.motor_a, motors.motor_b, 0}, {motors.motor_a, motors.motor_b, 0});
  for (const auto& [name, q] : angles) {
    const Joint& joint = robot.joint(name);
    EXPECT_GE(q, joint.lower) << name;
    EXPECT_LE(q, joint.upper) << name;
  }
}

}  // namespace
}  // namespace marlo::plants
