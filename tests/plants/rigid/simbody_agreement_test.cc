// The rigid gait-design model against the Simbody planar plant built from the
// same URDF: mass matrix, gravity vector and foot Jacobians at random
// configurations, in the rigid model's extended coordinates q_e = (x, z, q).
//
// The Simbody side is the generic multibody built by plants/simbody (sagittal
// planar root, hip abductions locked, parallelograms closed by constraints,
// rotors as spinning bodies). Its quantities are mapped into q_e without
// approximation where possible:
//   - M_e from Simbody's kinetic energy by polarization,
//     M_ij = T(e_i + e_j) - T(e_i) - T(e_j), with the velocity set from dq_e
//     (passive hinge rates from the closed loop, rotor rates from the gears);
//   - G_e and the foot Jacobians by a fourth-order central difference of
//     Simbody's potential energy and foot positions (truncation about 1e-13).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <iostream>
#include <random>

#include "plants/model/marlo_kinematics.h"
#include "plants/model/urdf_loader.h"
#include "plants/rigid/planar_rigid_model.h"
#include "plants/simbody/multibody_builder.h"

namespace marlo::plants {
namespace {

const RobotDescription& Marlo() {
  static const RobotDescription d =
      LoadRobotDescription(std::string(MARLO_SOURCE_DIR) + "/" + kMarloUrdfRelativePath);
  return d;
}

MultibodyModel MakePlanarMultibody() {
  MultibodyOptions options;
  options.root = RootMobility::kSagittalPlanar;
  options.locked_joints = {kMarloRightLeg.hip_abduction_joint, kMarloLeftLeg.hip_abduction_joint};
  options.rotor_inertia = true;
  options.joint_limits = false;  // the rigid model has no stops
  options.gravity = 9.81;
  return MultibodyModel(Marlo(), options);
}

// Sets the Simbody state to q_e, dq_e of the rigid model (right leg stance).
void SetState(MultibodyModel& mb, const ExtendedVector& qe, const ExtendedVector& dqe) {
  using namespace extended_index;
  const double theta = qe[kFirstJoint + planar_index::kTorsoPitch];
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(qe[kBaseX], 0, qe[kBaseZ]);
  mb.SetRootPose(pose);
  const MotorVector m = PlanarRigidModel::MotorAngles(qe.tail<5>());
  const MotorVector dm = PlanarRigidModel::MotorAngles(dqe.tail<5>());  // linear map
  struct LegValues {
    const MarloLegNames& names;
    double a, b, da, db;
  };
  for (const LegValues& leg :
       {LegValues{kMarloRightLeg, m[planar_motor::kStanceA], m[planar_motor::kStanceB],
                  dm[planar_motor::kStanceA], dm[planar_motor::kStanceB]},
        LegValues{kMarloLeftLeg, m[planar_motor::kSwingA], m[planar_motor::kSwingB],
                  dm[planar_motor::kSwingA], dm[planar_motor::kSwingB]}}) {
    mb.SetJointPosition(leg.names.motor_a_joint, leg.a);
    mb.SetJointPosition(leg.names.motor_b_joint, leg.b);
    mb.SetJointPosition(leg.names.four_bar_hinge_joint, leg.b - leg.a);
    mb.SetJointPosition(leg.names.lower_leg_hinge_joint, leg.a - leg.b);
  }
  mb.SetRootVelocity(Eigen::Vector3d(0, dqe[kFirstJoint + planar_index::kTorsoPitch], 0),
                     Eigen::Vector3d(dqe[kBaseX], 0, dqe[kBaseZ]));
  for (const LegValues& leg :
       {LegValues{kMarloRightLeg, m[planar_motor::kStanceA], m[planar_motor::kStanceB],
                  dm[planar_motor::kStanceA], dm[planar_motor::kStanceB]},
        LegValues{kMarloLeftLeg, m[planar_motor::kSwingA], m[planar_motor::kSwingB],
                  dm[planar_motor::kSwingA], dm[planar_motor::kSwingB]}}) {
    mb.SetJointVelocity(leg.names.motor_a_joint, leg.da);
    mb.SetJointVelocity(leg.names.motor_b_joint, leg.db);
    mb.SetJointVelocity(leg.names.four_bar_hinge_joint, leg.db - leg.da);
    mb.SetJointVelocity(leg.names.lower_leg_hinge_joint, leg.da - leg.db);
  }
}

ExtendedVector RandomConfiguration(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1, 1), knee(0.5, 2.5);
  ExtendedVector qe;
  qe << 0.5 * unit(rng), 1 + 0.2 * unit(rng), 0.3 * unit(rng), 0.6 * unit(rng), 0.6 * unit(rng),
      knee(rng), knee(rng);
  return qe;
}

// Fourth-order central difference of f along e_k.
template <typename F>
auto Derivative(const F& f, const ExtendedVector& qe, int k) {
  const double h = 1e-3;
  const ExtendedVector e = ExtendedVector::Unit(k);
  return ((8 * (f(qe + h * e) - f(qe - h * e)) - (f(qe + 2 * h * e) - f(qe - 2 * h * e))) /
          (12 * h))
      .eval();
}

TEST(SimbodyAgreementTest, MassMatrixGravityAndFootJacobiansMatchTheSimbodyPlanarPlant) {
  MultibodyModel mb = MakePlanarMultibody();
  const PlanarRigidModel model(Marlo());
  ASSERT_NEAR(mb.TotalMass(), model.total_mass(), 1e-9);
  std::mt19937 rng(42);
  double worst_mass = 0, worst_gravity = 0, worst_jacobian = 0, worst_foot = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const ExtendedVector qe = RandomConfiguration(rng);
    SetState(mb, qe, ExtendedVector::Zero());
    ASSERT_LT(mb.LoopConstraintError(), 1e-12);

    // Mass matrix by polarization of Simbody's kinetic energy.
    auto energy = [&](const ExtendedVector& dqe) {
      SetState(mb, qe, dqe);
      return mb.KineticEnergy();
    };
    ExtendedMatrix simbody_mass;
    ExtendedVector diagonal;
    for (int i = 0; i < 7; ++i) diagonal[i] = 2 * energy(ExtendedVector::Unit(i));
    for (int i = 0; i < 7; ++i) {
      simbody_mass(i, i) = diagonal[i];
      for (int j = i + 1; j < 7; ++j) {
        const double both = 2 * energy(ExtendedVector::Unit(i) + ExtendedVector::Unit(j));
        simbody_mass(i, j) = simbody_mass(j, i) = 0.5 * (both - diagonal[i] - diagonal[j]);
      }
    }
    const ExtendedDynamics dyn = model.Extended(qe, ExtendedVector::Zero());
    const double mass_error = (dyn.mass - simbody_mass).norm() / simbody_mass.norm();
    EXPECT_LT(mass_error, 1e-9) << "q_e = " << qe.transpose() << "\nrigid:\n"
                                << dyn.mass << "\nsimbody:\n"
                                << simbody_mass;
    worst_mass = std::max(worst_mass, mass_error);

    // Gravity: the gradient of Simbody's potential energy.
    auto potential = [&](const ExtendedVector& x) {
      SetState(mb, x, ExtendedVector::Zero());
      return Eigen::Matrix<double, 1, 1>(mb.PotentialEnergy());
    };
    ExtendedVector simbody_gravity;
    for (int k = 0; k < 7; ++k) simbody_gravity[k] = Derivative(potential, qe, k)(0);
    const double gravity_error = (dyn.gravity - simbody_gravity).norm() / simbody_gravity.norm();
    EXPECT_LT(gravity_error, 1e-9)
        << "rigid " << dyn.gravity.transpose() << "\nsimbody " << simbody_gravity.transpose();
    worst_gravity = std::max(worst_gravity, gravity_error);

    // Feet: positions and Jacobians of the contact sphere centres.
    for (const auto& [names, role] : {std::pair{&kMarloRightLeg, FootRole::kStance},
                                      std::pair{&kMarloLeftLeg, FootRole::kSwing}}) {
      const Eigen::Vector3d center = Marlo().contact(names->foot_contact).center;
      auto foot = [&](const ExtendedVector& x) {
        SetState(mb, x, ExtendedVector::Zero());
        const Eigen::Vector3d p = mb.PointPosition(names->lower_leg_link, center);
        return Eigen::Vector2d(p.x(), p.z());
      };
      const Eigen::Vector2d simbody_foot = foot(qe);
      worst_foot = std::max(worst_foot, (model.FootPosition(qe, role) - simbody_foot).norm());
      EXPECT_LT((model.FootPosition(qe, role) - simbody_foot).norm(), 1e-12);
      ExtendedJacobian simbody_jacobian;
      for (int k = 0; k < 7; ++k) simbody_jacobian.col(k) = Derivative(foot, qe, k);
      const ExtendedJacobian rigid_jacobian = model.FootJacobian(qe, role);
      const double jacobian_error =
          (rigid_jacobian - simbody_jacobian).norm() / simbody_jacobian.norm();
      EXPECT_LT(jacobian_error, 1e-9) << "rigid\n"
                                      << rigid_jacobian << "\nsimbody\n"
                                      << simbody_jacobian;
      worst_jacobian = std::max(worst_jacobian, jacobian_error);
    }
  }
  std::cout << "worst relative error vs Simbody: mass matrix " << worst_mass << ", gravity "
            << worst_gravity << ", foot Jacobian " << worst_jacobian << "; foot position "
            << worst_foot << " m\n";
}

TEST(SimbodyAgreementTest, FreeFlightAccelerationsMatchWithTorquesAndVelocities) {
  // The whole floating dynamics (mass matrix, velocity products, gravity,
  // input map, rotors): Simbody's constrained accelerations of the four motor
  // joints against M_e^-1 (B_e u - bias_e), in flight (no contact).
  MultibodyModel mb = MakePlanarMultibody();
  const PlanarRigidModel model(Marlo());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  double worst = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const ExtendedVector qe = RandomConfiguration(rng);
    ExtendedVector dqe;
    for (int i = 0; i < 7; ++i) dqe[i] = 2 * unit(rng);
    MotorVector u;
    for (int i = 0; i < 4; ++i) u[i] = 5 * unit(rng);
    SetState(mb, qe, dqe);
    const double n = model.gear_ratio();
    const Eigen::VectorXd udot = mb.Accelerations({{kMarloRightLeg.motor_a_joint, n * u[0]},
                                                   {kMarloRightLeg.motor_b_joint, n * u[1]},
                                                   {kMarloLeftLeg.motor_a_joint, n * u[2]},
                                                   {kMarloLeftLeg.motor_b_joint, n * u[3]}});
    const ExtendedVector ddqe = model.ExtendedAcceleration(qe, dqe, u);
    const MotorVector rigid = PlanarRigidModel::MotorAngles(ddqe.tail<5>());
    MotorVector simbody;
    simbody << udot[mb.VelocityIndex(kMarloRightLeg.motor_a_joint)],
        udot[mb.VelocityIndex(kMarloRightLeg.motor_b_joint)],
        udot[mb.VelocityIndex(kMarloLeftLeg.motor_a_joint)],
        udot[mb.VelocityIndex(kMarloLeftLeg.motor_b_joint)];
    const double error = (rigid - simbody).norm() / simbody.norm();
    EXPECT_LT(error, 1e-9) << "rigid " << rigid.transpose() << "\nsimbody " << simbody.transpose();
    worst = std::max(worst, error);
  }
  std::cout << "worst relative error of the free-flight motor accelerations vs Simbody: " << worst
            << "\n";
}

}  // namespace
}  // namespace marlo::plants
