#include "plants/tree/tree_multibody.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "plants/model/urdf_loader.h"
#include "tests/plants/common/double_pendulum_closed_form.h"
#include "tests/plants/common/test_robots.h"

namespace marlo::plants {
namespace {

const std::string kSourceDir = MARLO_SOURCE_DIR;

TreeMultibodyOptions Welded() { return {}; }

TEST(TreeMultibodyTest, DoublePendulumMatchesClosedForm) {
  const RobotDescription robot =
      LoadRobotDescription(kSourceDir + "/models/test/double_pendulum.urdf");
  TreeMultibody tree(robot, Welded());
  ASSERT_EQ(tree.num_velocities(), 2);
  ASSERT_EQ(tree.num_positions(), 2);
  const int i = tree.VelocityIndex("shoulder"), j = tree.VelocityIndex("elbow");
  const testing::DoublePendulum closed_form;
  const double states[][4] = {{0.3, -0.7, 1.1, -0.4}, {2.0, 1.2, -3.0, 0.5}, {0, 0, 0, 0}};
  for (const auto& s : states) {
    Eigen::VectorXd q(2), u(2);
    q << s[0], s[1];
    u << s[2], s[3];
    // The description orders the coordinates; reorder to (shoulder, elbow).
    Eigen::VectorXd qt(2), ut(2);
    qt(i) = q(0), qt(j) = q(1), ut(i) = u(0), ut(j) = u(1);
    tree.SetState(qt, ut);
    const Eigen::Matrix2d expected = closed_form.M(s[1]);
    const Eigen::MatrixXd M = tree.MassMatrix();
    EXPECT_NEAR(M(i, i), expected(0, 0), 1e-12);
    EXPECT_NEAR(M(i, j), expected(0, 1), 1e-12);
    EXPECT_NEAR(M(j, j), expected(1, 1), 1e-12);
    const Eigen::Vector2d tau(0.8, -0.3);
    tree.AddGeneralizedForce(i, tau[0]);
    tree.AddGeneralizedForce(j, tau[1]);
    const Eigen::VectorXd udot = tree.Accelerations();
    const Eigen::Vector2d expected_udot = closed_form.Accelerations(s[0], s[1], s[2], s[3], tau);
    EXPECT_NEAR(udot[i], expected_udot[0], 1e-10);
    EXPECT_NEAR(udot[j], expected_udot[1], 1e-10);
    // Energy: kinetic 1/2 u^T M u; gravity from the rods' centres.
    EXPECT_NEAR(tree.KineticEnergy(), 0.5 * ut.dot(M * ut), 1e-12);
  }
}

// A free body with a full inertia tensor and an offset, rotated centre of
// mass: the inertia conversion (kinetic energy 1/2 w^T I_com w with the
// centre of mass at rest), free fall of the centre of mass, and Euler's
// equations for the rotation.
TEST(TreeMultibodyTest, FreeBodyFallsAndTurnsAsEulersEquationsSay) {
  const RobotDescription robot = testing::FreeBlock();
  TreeMultibodyOptions options;
  options.multibody.root = RootMobility::kFloating;
  TreeMultibody tree(robot, options);
  ASSERT_EQ(tree.num_positions(), 7);
  ASSERT_EQ(tree.num_velocities(), 6);
  const Eigen::Quaterniond quat(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Matrix3d R = quat.toRotationMatrix();
  const Inertial& inertial = robot.links[0].inertial;
  const Eigen::Vector3d w(0.4, -1.3, 0.9);
  const Eigen::Vector3d com_offset = R * inertial.com;
  Eigen::VectorXd q(7), u(6);
  q << 0.5, 0.1, 1.0, quat.w(), quat.x(), quat.y(), quat.z();
  u << w, -w.cross(com_offset);
  tree.SetState(q, u);
  const Eigen::Matrix3d I = R * inertial.inertia_about_com * R.transpose();
  EXPECT_NEAR(tree.KineticEnergy(), 0.5 * w.dot(I * w), 1e-12);
  EXPECT_NEAR(tree.TotalMass(), 2.0, 1e-15);
  EXPECT_LT((tree.CenterOfMass() - (q.head<3>() + com_offset)).norm(), 1e-12);
  EXPECT_LT(tree.CenterOfMassVelocity().norm(), 1e-12);
  const Eigen::VectorXd udot = tree.Accelerations();
  const Eigen::Vector3d wdot = I.inverse() * (-w.cross(I * w));
  EXPECT_LT((udot.head<3>() - wdot).norm(), 1e-10) << udot.head<3>().transpose();
  const Eigen::Vector3d com_acceleration = tree.PointAcceleration(0, inertial.com);
  EXPECT_LT((com_acceleration - Eigen::Vector3d(0, 0, -9.81)).norm(), 1e-10)
      << com_acceleration.transpose();
  // A force through the centre of mass only translates it.
  tree.SetState(q, u);
  tree.AddBodyForce(0, tree.CenterOfMass(), Eigen::Vector3d(4, -2, 19.62));
  const Eigen::VectorXd pushed = tree.Accelerations();
  EXPECT_LT((pushed.head<3>() - wdot).norm(), 1e-10);
  EXPECT_LT((tree.PointAcceleration(0, inertial.com) - Eigen::Vector3d(2, -1, 0)).norm(), 1e-10);
}

// A geared rotor adds N^2 J to the joint it drives when the housing is still.
TEST(TreeMultibodyTest, RotorInertiaIsReflectedThroughTheGear) {
  const RobotDescription robot = testing::GearedArm();
  // The same arm on a base of its own mass, which can then move.
  const RobotDescription on_a_cart = testing::GearedArm(/*massive_base=*/true);
  TreeMultibodyOptions no_rotor;
  no_rotor.multibody.rotor_inertia = false;
  // On a welded base the rotor spins on the world; on a base that only
  // translates the housing does not turn either: both reflect N^2 J.
  TreeMultibody welded(robot, Welded());
  const double theta = 0.4, torque = 3.0, I_pivot = 0.1 + 1.0 * 0.25;
  const double gravity_torque = -9.81 * 1.0 * 0.5 * std::sin(theta);
  Eigen::VectorXd q(1), u(1);
  q << theta;
  u << 2.0;
  welded.SetState(q, u);
  welded.AddGeneralizedForce(0, torque);
  EXPECT_NEAR(welded.Accelerations()[0], (torque + gravity_torque) / (I_pivot + 50.0 * 50.0 * 1e-3),
              1e-10);

  TreeMultibodyOptions sliding;
  sliding.multibody.root = RootMobility::kSagittalPlanar;
  sliding.root_orientation_fixed = true;  // the base only translates: the housing is still
  for (const bool rotor : {true, false}) {
    sliding.multibody.rotor_inertia = rotor;
    TreeMultibody tree(on_a_cart, sliding);
    ASSERT_EQ(tree.num_velocities(), 3);  // x, z, pivot
    const int i = tree.VelocityIndex("pivot");
    Eigen::VectorXd qs = Eigen::VectorXd::Zero(3), us = Eigen::VectorXd::Zero(3);
    qs(tree.PositionIndex("pivot")) = theta;
    us(i) = 2.0;
    tree.SetState(qs, us);
    const double reflected = rotor ? 50.0 * 50.0 * 1e-3 : 0.0;
    EXPECT_NEAR(tree.KineticEnergy(), 0.5 * (I_pivot + reflected) * 4.0, 1e-9);
    EXPECT_NEAR(tree.MassMatrix()(i, i), I_pivot + reflected, 1e-9);
  }
}

TEST(TreeMultibodyTest, RejectsWhatItCannotRepresent) {
  const RobotDescription& marlo = testing::Marlo();
  TreeMultibodyOptions options;
  options.multibody.root = RootMobility::kFloating;
  options.multibody.loops = LoopClosureModel::kParallelogramCouplers;
  EXPECT_NO_THROW(TreeMultibody(marlo, options));

  auto message = [](const RobotDescription& robot, const TreeMultibodyOptions& o) {
    try {
      TreeMultibody tree(robot, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no exception)");
  };
  RobotDescription skewed = marlo;
  skewed.loops[0].point2.z() += 0.05;
  EXPECT_NE(message(skewed, options)
                .find("loop '" + marlo.loops[0].name + "' does not close as a parallelogram"),
            std::string::npos)
      << message(skewed, options);

  TreeMultibodyOptions point_in_plane = options;
  point_in_plane.multibody.loops = LoopClosureModel::kPointInPlane;
  EXPECT_NE(message(marlo, point_in_plane).find("closes only parallelograms"), std::string::npos);

  TreeMultibodyOptions locked = options;
  locked.multibody.locked_joints = {"knee"};
  EXPECT_NE(message(marlo, locked).find("locked_joints names joint 'knee'"), std::string::npos);
  locked.multibody.locked_joints = {"left_four_bar_hinge"};
  EXPECT_NE(message(marlo, locked).find("' is locked"), std::string::npos)
      << message(marlo, locked);

  const std::string floating_child = R"(<robot name="two">
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint>
  </robot>)";
  EXPECT_NE(message(ParseRobotDescription(floating_child, "two.urdf"), options)
                .find("joint 'free' is floating, below the root link"),
            std::string::npos)
      << message(ParseRobotDescription(floating_child, "two.urdf"), options);
}

}  // namespace
}  // namespace marlo::plants
