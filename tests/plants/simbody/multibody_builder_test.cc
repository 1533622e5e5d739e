#include "plants/simbody/multibody_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "plants/model/urdf_loader.h"
#include "tests/plants/common/double_pendulum_closed_form.h"
#include "tests/plants/common/test_robots.h"

namespace marlo::plants {
namespace {

const std::string kSourceDir = MARLO_SOURCE_DIR;

using testing::DoublePendulum;

TEST(MultibodyBuilderTest, DoublePendulumMatchesClosedForm) {
  const RobotDescription robot =
      LoadRobotDescription(kSourceDir + "/models/test/double_pendulum.urdf");
  MultibodyModel model(robot);
  ASSERT_EQ(model.joint_names(), (std::vector<std::string>{"shoulder", "elbow"}));
  ASSERT_EQ(model.num_velocities(), 2);
  const DoublePendulum closed_form;
  const double states[][4] = {{0.3, -0.7, 1.1, -0.4}, {2.0, 1.2, -3.0, 0.5}, {0, 0, 0, 0}};
  for (const auto& s : states) {
    model.SetJointPosition("shoulder", s[0]);
    model.SetJointPosition("elbow", s[1]);
    model.SetJointVelocity("shoulder", s[2]);
    model.SetJointVelocity("elbow", s[3]);
    const Eigen::MatrixXd M = model.MassMatrix();
    const int i = model.VelocityIndex("shoulder"), j = model.VelocityIndex("elbow");
    const Eigen::Matrix2d expected = closed_form.M(s[1]);
    EXPECT_NEAR(M(i, i), expected(0, 0), 1e-12);
    EXPECT_NEAR(M(i, j), expected(0, 1), 1e-12);
    EXPECT_NEAR(M(j, j), expected(1, 1), 1e-12);

    const Eigen::Vector2d tau(0.8, -0.3);
    const Eigen::VectorXd udot = model.Accelerations({{"shoulder", tau[0]}, {"elbow", tau[1]}});
    const Eigen::Vector2d expected_udot = closed_form.Accelerations(s[0], s[1], s[2], s[3], tau);
    EXPECT_NEAR(udot[i], expected_udot[0], 1e-10);
    EXPECT_NEAR(udot[j], expected_udot[1], 1e-10);
  }
}

// A single free body with a full inertia tensor and an offset, rotated centre
// of mass: with the centre of mass at rest, the kinetic energy is
// 1/2 w^T I_com w in world axes, which checks the URDF-to-Simbody inertia
// conversion (shift to the body origin, argument order).
TEST(MultibodyBuilderTest, InertiaConversionMatchesKineticEnergy) {
  const RobotDescription robot = testing::FreeBlock();
  MultibodyOptions options;
  options.root = RootMobility::kFloating;
  MultibodyModel model(robot, options);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.5, 0.1, 1.0);
  model.SetRootPose(pose);
  const Inertial& inertial = robot.links[0].inertial;
  const Eigen::Vector3d w(0.4, -1.3, 0.9);
  const Eigen::Vector3d com_offset_world = pose.linear() * inertial.com;
  model.SetRootVelocity(w, -w.cross(com_offset_world));
  const Eigen::Matrix3d I_world =
      pose.linear() * inertial.inertia_about_com * pose.linear().transpose();
  EXPECT_NEAR(model.KineticEnergy(), 0.5 * w.dot(I_world * w), 1e-12);
  EXPECT_NEAR(model.TotalMass(), 2.0, 1e-15);
  EXPECT_LT((model.CenterOfMass() - pose * inertial.com).norm(), 1e-12);
}

// A geared rotor adds N^2 J to the joint it drives when the housing is still,
// and gravity plus the joint torque then accelerate both.
TEST(MultibodyBuilderTest, RotorInertiaIsReflectedThroughTheGear) {
  const RobotDescription robot = testing::GearedArm();
  MultibodyModel with_rotor(robot);
  MultibodyOptions no_rotor_options;
  no_rotor_options.rotor_inertia = false;
  MultibodyModel without_rotor(robot, no_rotor_options);
  const double theta = 0.4, torque = 3.0;
  const double I_pivot = 0.1 + 1.0 * 0.25;
  const double gravity_torque = -9.81 * 1.0 * 0.5 * std::sin(theta);
  for (MultibodyModel* model : {&with_rotor, &without_rotor}) {
    model->SetJointPosition("pivot", theta);
    model->SetJointVelocity("pivot", 2.0);
  }
  const double reflected = 50.0 * 50.0 * 1e-3;
  const int i = with_rotor.VelocityIndex("pivot");
  EXPECT_NEAR(with_rotor.Accelerations({{"pivot", torque}})[i],
              (torque + gravity_torque) / (I_pivot + reflected), 1e-10);
  EXPECT_NEAR(without_rotor.Accelerations({{"pivot", torque}})[0],
              (torque + gravity_torque) / I_pivot, 1e-10);
  EXPECT_NEAR(with_rotor.KineticEnergy(), 0.5 * (I_pivot + reflected) * 4.0, 1e-12);
}

TEST(MultibodyBuilderTest, RejectsUnknownLockedJoint) {
  const RobotDescription robot =
      LoadRobotDescription(kSourceDir + "/models/test/double_pendulum.urdf");
  MultibodyOptions options;
  options.locked_joints = {"knee"};
  try {
    MultibodyModel model(robot, options);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("locked_joints names joint 'knee'"), std::string::npos)
        << e.what();
  }
  options.locked_joints = {};
  options.gravity = std::nan("");
  EXPECT_THROW(MultibodyModel(robot, options), std::invalid_argument);
}

}  // namespace
}  // namespace marlo::plants

namespace marlo::plants {
namespace {

RobotDescription MarloDescription() {
  return LoadRobotDescription(std::string(MARLO_SOURCE_DIR) + "/models/marlo/marlo.urdf");
}

// The generic path: point-in-plane loop closures, assembled by Simbody's
// Assembler from the motor angles alone, give the parallelogram's hinge
// angles (four-bar hinge = q_B - q_A, lower-leg hinge = q_A - q_B).
// Both engines set a joint by one coordinate, so a multi-dof joint below the
// root would be half set (a floating joint's first coordinate is the
// quaternion's w): Simbody refuses it as the joint-space engine does, and a
// locked one builds.
TEST(MultibodyBuilderTest, RefusesAFloatingOrPlanarJointBelowTheRoot) {
  for (const std::string type : {"floating", "planar"}) {
    const std::string text = R"(<robot name="two">
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="free" type=")" +
                             type +
                             R"("><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
  </robot>)";
    const RobotDescription robot = ParseRobotDescription(text, "two.urdf");
    try {
      MultibodyModel model(robot);
      ADD_FAILURE() << type << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("robot 'two' (two.urdf): joint 'free' is " + type +
                                           ", below the root link"),
                std::string::npos)
          << e.what();
    }
    MultibodyOptions locked;
    locked.locked_joints = {"free"};
    EXPECT_NO_THROW(MultibodyModel(robot, locked)) << type;
  }
}

TEST(MultibodyBuilderTest, AssemblesMarloLoopsWithPointInPlane) {
  MultibodyOptions options;
  options.root = RootMobility::kFloating;
  options.loops = LoopClosureModel::kPointInPlane;
  MultibodyModel model(MarloDescription(), options);
  EXPECT_EQ(model.num_loop_equations(), 4);
  const double qa = -0.6, qb = 0.5;
  for (const char* side : {"left", "right"}) {
    const std::string s = side;
    model.SetJointPosition(s + "_motor_a", qa);
    model.SetJointPosition(s + "_motor_b", qb);
    // A rough guess; the assembler finds the rest.
    model.SetJointPosition(s + "_four_bar_hinge", 1.0);
    model.SetJointPosition(s + "_lower_leg_hinge", -1.0);
  }
  const double error = model.AssembleLoops(
      {"left_motor_a", "left_motor_b", "right_motor_a", "right_motor_b"}, 1e-12);
  EXPECT_LT(error, 1e-10);
  for (const char* side : {"left", "right"}) {
    const std::string s = side;
    EXPECT_NEAR(model.JointPosition(s + "_motor_a"), qa, 1e-15);
    EXPECT_NEAR(model.JointPosition(s + "_four_bar_hinge"), qb - qa, 1e-9);
    EXPECT_NEAR(model.JointPosition(s + "_lower_leg_hinge"), qa - qb, 1e-9);
  }
}

TEST(MultibodyBuilderTest, RejectsALoopThatIsNotAParallelogram) {
  RobotDescription robot = MarloDescription();
  robot.loops[0].point2.z() += 0.05;  // the four-bar link now closes off the lower leg's axis
  MultibodyOptions options;
  options.root = RootMobility::kFloating;
  options.loops = LoopClosureModel::kParallelogramCouplers;
  try {
    MultibodyModel model(robot, options);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("does not close as a parallelogram"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(robot.loops[0].name), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace marlo::plants
