#include "plants/rigid/planar_rigid_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <random>

#include "plants/model/forward_kinematics.h"
#include "plants/model/marlo_kinematics.h"
#include "plants/model/urdf_loader.h"

namespace marlo::plants {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const RobotDescription& Marlo() {
  static const RobotDescription d =
      LoadRobotDescription(std::string(MARLO_SOURCE_DIR) + "/" + kMarloUrdfRelativePath);
  return d;
}

const PlanarRigidModel& Model() {
  static const PlanarRigidModel m(Marlo());
  return m;
}

// A walking-like configuration: torso near upright, knees bent within the
// mechanical range, legs within +-0.6 rad.
PlanarVector RandomConfiguration(std::mt19937& rng) {
  std::uniform_real_distribution<double> pitch(-0.3, 0.3), leg(-0.6, 0.6), knee(0.5, 2.5);
  PlanarVector q;
  q << pitch(rng), leg(rng), leg(rng), knee(rng), knee(rng);
  return q;
}

PlanarVector RandomVelocity(std::mt19937& rng, double scale = 2.0) {
  std::uniform_real_distribution<double> v(-scale, scale);
  PlanarVector dq;
  for (int i = 0; i < 5; ++i) dq[i] = v(rng);
  return dq;
}

ExtendedVector RandomExtended(std::mt19937& rng) {
  std::uniform_real_distribution<double> p(-1.0, 1.0);
  ExtendedVector qe;
  qe << p(rng), 1.0 + p(rng), RandomConfiguration(rng);
  return qe;
}

ExtendedVector RandomExtendedVelocity(std::mt19937& rng) {
  std::uniform_real_distribution<double> v(-1.0, 1.0);
  ExtendedVector dqe;
  dqe << v(rng), v(rng), RandomVelocity(rng);
  return dqe;
}

// Sagittal (x, z) of a 3D vector, turned by the torso pitch (rotation about +y).
Eigen::Vector2d WorldSagittal(double pitch, const Eigen::Vector3d& in_torso) {
  const Eigen::Vector3d w = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * in_torso;
  return {w.x(), w.z()};
}

// The URDF tree's joint angles for q with the right leg as stance.
JointAngles TreeAngles(const PlanarVector& q) {
  const MotorVector m = PlanarRigidModel::MotorAngles(q);
  MarloLegAngles right, left;
  right.motor_a = m[planar_motor::kStanceA];
  right.motor_b = m[planar_motor::kStanceB];
  left.motor_a = m[planar_motor::kSwingA];
  left.motor_b = m[planar_motor::kSwingB];
  return TreeJointAngles(left, right);
}

// --- Construction ------------------------------------------------------------

TEST(PlanarRigidModelTest, ReadsMarloFromTheUrdf) {
  const PlanarRigidModel& model = Model();
  EXPECT_NEAR(model.total_mass(), Marlo().total_mass(), 1e-12);
  EXPECT_DOUBLE_EQ(model.gear_ratio(), 50.0);
  EXPECT_DOUBLE_EQ(model.rotor_inertia(), 9.6e-4);
  EXPECT_DOUBLE_EQ(model.motor_torque_limit(), 5.0);
  EXPECT_DOUBLE_EQ(model.foot_radius(), 0.02);
  EXPECT_LT(model.sagittal_asymmetry(), 1e-12);  // the URDF's legs are mirror images
  ASSERT_EQ(model.bodies().size(), 9u);
  EXPECT_EQ(model.bodies()[0].name, "torso");
  EXPECT_THAT(model.bodies()[0].links,
              ::testing::UnorderedElementsAre("torso", "right_hip", "left_hip"));
  EXPECT_EQ(model.bodies()[1].name, "right_shin");
  EXPECT_EQ(model.bodies()[2].name, "right_four_bar");
  EXPECT_EQ(model.bodies()[3].name, "right_thigh");
  EXPECT_EQ(model.bodies()[4].name, "right_lower_leg");
  EXPECT_EQ(model.bodies()[5].name, "left_shin");

  const PlanarRigidModel left(Marlo(), {.stance_side = StanceSide::kLeft});
  EXPECT_EQ(left.bodies()[1].name, "left_shin");
  EXPECT_EQ(left.bodies()[5].name, "right_shin");
}

TEST(PlanarRigidModelTest, LumpedTorsoInertiaIsTheParallelAxisSum) {
  // Torso + both hips about their joint centre of mass, about y.
  const RobotDescription& d = Marlo();
  double mass = 0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const char* name : {"torso", "right_hip", "left_hip"}) {
    mass += d.link(name).inertial.mass;
    moment += d.link(name).inertial.mass * d.link(name).inertial.com;
  }
  const Eigen::Vector3d com = moment / mass;
  double inertia = 0;
  for (const char* name : {"torso", "right_hip", "left_hip"}) {
    const Inertial& in = d.link(name).inertial;
    const Eigen::Vector3d r = in.com - com;
    inertia += in.inertia_about_com(1, 1) + in.mass * (r.x() * r.x() + r.z() * r.z());
  }
  EXPECT_NEAR(Model().bodies()[0].mass, mass, 1e-12);
  // Less the four leg rotors' axial inertia, which spin as bodies of their own.
  EXPECT_NEAR(Model().bodies()[0].inertia_yy, inertia - 4 * Model().rotor_inertia(), 1e-12);
  const PlanarRigidModel locked_rotors(d, {.include_rotor_inertia = false});
  EXPECT_NEAR(locked_rotors.bodies()[0].inertia_yy, inertia, 1e-12);
}

TEST(PlanarRigidModelTest, CoordinateMapsRoundTrip) {
  std::mt19937 rng(1);
  for (int i = 0; i < 20; ++i) {
    const PlanarVector q = RandomConfiguration(rng);
    const MotorVector m = PlanarRigidModel::MotorAngles(q);
    EXPECT_NEAR(m[planar_motor::kStanceB] - m[planar_motor::kStanceA],
                q[planar_index::kStanceKneeAngle], 1e-15);
    EXPECT_NEAR(0.5 * (m[planar_motor::kSwingA] + m[planar_motor::kSwingB]),
                q[planar_index::kSwingLegAngle], 1e-15);
    EXPECT_LT((PlanarRigidModel::FromMotorAngles(q[0], m) - q).norm(), 1e-15);
    EXPECT_EQ(PlanarRigidModel::Relabel(PlanarRigidModel::Relabel(q)), q);
  }
}

// --- Kinematics ----------------------------------------------------------------

TEST(PlanarRigidModelTest, KinematicsAgreeWithTheUrdfTreeAndTheClosedForm) {
  const RobotDescription& d = Marlo();
  const PlanarRigidModel& model = Model();
  const MarloLegGeometry geometry = MarloLegGeometryFrom(d);
  std::mt19937 rng(2);
  for (int i = 0; i < 50; ++i) {
    const PlanarVector q = RandomConfiguration(rng);
    const double pitch = q[planar_index::kTorsoPitch];
    const std::vector<Eigen::Isometry3d> poses = LinkPosesInRoot(d, TreeAngles(q));
    for (const LoopClosure& loop : d.loops) {
      ASSERT_LT(LoopClosureGap(d, poses, loop).norm(), 1e-12) << loop.name;
    }
    const Eigen::Vector3d right_foot = ContactCenterInRoot(d, poses, d.contact("right_foot"));
    const Eigen::Vector3d left_foot = ContactCenterInRoot(d, poses, d.contact("left_foot"));
    // Hip (torso origin) relative to the stance (right) foot.
    EXPECT_LT((model.HipPosition(q) - WorldSagittal(pitch, -right_foot)).norm(), 1e-14);
    EXPECT_LT((model.SwingFootPosition(q) - WorldSagittal(pitch, left_foot - right_foot)).norm(),
              1e-14);
    const Eigen::Vector3d com = CenterOfMassInRoot(d, poses);
    EXPECT_LT((model.CenterOfMass(q) - WorldSagittal(pitch, com - right_foot)).norm(), 1e-14);

    // The closed form of marlo_kinematics: foot relative to the hip hinge.
    const MotorVector m = PlanarRigidModel::MotorAngles(q);
    const Eigen::Vector3d swing_closed =
        FootRelativeToHipHinge(m[planar_motor::kSwingA], m[planar_motor::kSwingB], geometry);
    const Eigen::Vector3d stance_closed =
        FootRelativeToHipHinge(m[planar_motor::kStanceA], m[planar_motor::kStanceB], geometry);
    EXPECT_LT(
        (model.SwingFootPosition(q) - WorldSagittal(pitch, swing_closed - stance_closed)).norm(),
        1e-14);
    // Leg length cos(qKA / 2) and direction qLA (absolute: theta + qLA).
    const Eigen::Vector2d hip_to_foot = -model.HipPosition(q);
    EXPECT_NEAR(hip_to_foot.norm(), std::cos(0.5 * q[planar_index::kStanceKneeAngle]), 1e-14);
    const double direction = pitch + q[planar_index::kStanceLegAngle];
    EXPECT_LT((hip_to_foot -
               hip_to_foot.norm() * Eigen::Vector2d(-std::sin(direction), -std::cos(direction)))
                  .norm(),
              1e-14);
  }
}

TEST(PlanarRigidModelTest, VelocitiesAndJacobiansAreDerivativesOfPositions) {
  const PlanarRigidModel& model = Model();
  std::mt19937 rng(3);
  const double h = 1e-6;
  for (int i = 0; i < 20; ++i) {
    const PlanarVector q = RandomConfiguration(rng);
    const PlanarVector dq = RandomVelocity(rng);
    auto central = [&](const std::function<Eigen::Vector2d(const PlanarVector&)>& f) {
      return Eigen::Vector2d((f(q + h * dq) - f(q - h * dq)) / (2 * h));
    };
    auto swing = [&](const PlanarVector& x) { return model.SwingFootPosition(x); };
    auto hip = [&](const PlanarVector& x) { return model.HipPosition(x); };
    auto com = [&](const PlanarVector& x) { return model.CenterOfMass(x); };
    EXPECT_LT((model.SwingFootVelocity(q, dq) - central(swing)).norm(), 1e-8);
    EXPECT_LT((model.SwingFootJacobian(q) * dq - model.SwingFootVelocity(q, dq)).norm(), 1e-14);
    EXPECT_LT((model.HipVelocity(q, dq) - central(hip)).norm(), 1e-8);
    EXPECT_LT((model.CenterOfMassVelocity(q, dq) - central(com)).norm(), 1e-8);

    ExtendedVector qe = RandomExtended(rng), dqe = RandomExtendedVelocity(rng);
    for (FootRole foot : {FootRole::kStance, FootRole::kSwing}) {
      const Eigen::Vector2d v = model.FootVelocity(qe, dqe, foot);
      EXPECT_LT((model.FootJacobian(qe, foot) * dqe - v).norm(), 1e-14);
      const Eigen::Vector2d fd =
          (model.FootPosition(qe + h * dqe, foot) - model.FootPosition(qe - h * dqe, foot)) /
          (2 * h);
      EXPECT_LT((v - fd).norm(), 1e-8);
      // Jdot dq = d/dt (J dq) along the motion with dq held.
      const Eigen::Vector2d jdot_fd = (model.FootJacobian(qe + h * dqe, foot) * dqe -
                                       model.FootJacobian(qe - h * dqe, foot) * dqe) /
                                      (2 * h);
      EXPECT_LT((model.FootJacobianDotTimesVelocity(qe, dqe, foot) - jdot_fd).norm(), 1e-7);
    }
  }
}

// --- Mass matrix, Coriolis and gravity ------------------------------------------

TEST(PlanarRigidModelTest, MassMatricesAreSymmetricPositiveDefinite) {
  const PlanarRigidModel& model = Model();
  std::mt19937 rng(4);
  for (int i = 0; i < 100; ++i) {
    const PlanarVector q = RandomConfiguration(rng);
    const PlanarMatrix m = model.SingleSupport(q, PlanarVector::Zero()).mass;
    EXPECT_LT((m - m.transpose()).norm(), 1e-15 * m.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<PlanarMatrix>(m).eigenvalues().minCoeff(), 0.0);
    const ExtendedVector qe = RandomExtended(rng);
    const ExtendedMatrix me = model.Extended(qe, ExtendedVector::Zero()).mass;
    EXPECT_LT((me - me.transpose()).norm(), 1e-15 * me.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<ExtendedMatrix>(me).eigenvalues().minCoeff(), 0.0);
  }
}

TEST(PlanarRigidModelTest, MassMatricesGiveTheBodiesKineticEnergy) {
  // ExtendedKineticEnergy sums 1/2 m v^2 + 1/2 I w^2 over the bodies (and the
  // rotors) directly; the mass matrices come from the precomputed patterns.
  const PlanarRigidModel& model = Model();
  std::mt19937 rng(5);
  for (int i = 0; i < 50; ++i) {
    const ExtendedVector qe = RandomExtended(rng), dqe = RandomExtendedVelocity(rng);
    const double direct = model.ExtendedKineticEnergy(qe, dqe);
    const double quadratic = 0.5 * dqe.dot(model.Extended(qe, dqe).mass * dqe);
    EXPECT_NEAR(quadratic, direct, 1e-13 * direct);

    const PlanarVector q = RandomConfiguration(rng), dq = RandomVelocity(rng);
    ExtendedVector qe_pinned, dqe_pinned;
    model.ToExtended(q, dq, Eigen::Vector2d(0.3, 0.1), &qe_pinned, &dqe_pinned);
    EXPECT_LT(model.FootVelocity(qe_pinned, dqe_pinned, FootRole::kStance).norm(), 1e-15);
    EXPECT_LT((model.FootPosition(qe_pinned, FootRole::kStance) - Eigen::Vector2d(0.3, 0.1)).norm(),
              1e-15);
    const double pinned = model.KineticEnergy(q, dq);
    EXPECT_NEAR(pinned, model.ExtendedKineticEnergy(qe_pinned, dqe_pinned), 1e-13 * pinned);
    EXPECT_NEAR(model.PotentialEnergy(q) + model.total_mass() * model.gravity() * 0.1,
                model.ExtendedPotentialEnergy(qe_pinned), 1e-12);
  }
}

TEST(PlanarRigidModelTest, RotorInertiaAddsHalfJmThetaDotPlusNqDotSquared) {
  const PlanarRigidModel with(Marlo());
  const PlanarRigidModel without(Marlo(), {.include_rotor_inertia = false});
  std::mt19937 rng(6);
  const double n = with.gear_ratio(), jm = with.rotor_inertia();
  for (int i = 0; i < 10; ++i) {
    const PlanarVector q = RandomConfiguration(rng), dq = RandomVelocity(rng);
    const MotorVector dm = PlanarRigidModel::MotorAngles(dq);  // linear map
    // Each rotor spins at theta_dot + N qdot_m; its axial inertia, which the
    // hip link's mass properties include, no longer turns rigidly with the torso.
    const double theta_dot = dq[planar_index::kTorsoPitch];
    double rotor = -4 * 0.5 * jm * theta_dot * theta_dot;
    for (int m = 0; m < 4; ++m) {
      const double w = theta_dot + n * dm[m];
      rotor += 0.5 * jm * w * w;
    }
    EXPECT_NEAR(with.KineticEnergy(q, dq) - without.KineticEnergy(q, dq), rotor, 1e-12 * rotor);
    // Rotors add no velocity-product or gravity terms (their inertia is constant).
    EXPECT_LT((with.SingleSupport(q, dq).bias - without.SingleSupport(q, dq).bias).norm(), 1e-12);
  }
}

TEST(PlanarRigidModelTest, GravityIsThePotentialGradient) {
  const PlanarRigidModel& model = Model();
  std::mt19937 rng(7);
  const double h = 1e-6;
  for (int i = 0; i < 20; ++i) {
    const PlanarVector q = RandomConfiguration(rng);
    const PlanarVector g = model.SingleSupport(q, PlanarVector::Zero()).gravity;
    EXPECT_LT((model.SingleSupport(q, PlanarVector::Zero()).bias - g).norm(), 1e-15);
    for (int k = 0; k < 5; ++k) {
      const PlanarVector e = PlanarVector::Unit(k);
      const double fd =
          (model.PotentialEnergy(q + h * e) - model.PotentialEnergy(q - h * e)) / (2 * h);
      EXPECT_NEAR(g[k], fd, 1e-7 * std::max(1.0, g.norm()));
    }
    const ExtendedVector qe = RandomExtended(rng);
    const ExtendedVector ge = model.Extended(qe, ExtendedVector::Zero()).gravity;
    for (int k = 0; k < 7; ++k) {
      const ExtendedVector e = ExtendedVector::Unit(k);
      const double fd =
          (model.ExtendedPotentialEnergy(qe + h * e) - model.ExtendedPotentialEnergy(qe - h * e)) /
          (2 * h);
      EXPECT_NEAR(ge[k], fd, 1e-7 * std::max(1.0, ge.norm()));
    }
  }
}

// The velocity-product terms against the Lagrangian, by central differences of
// M: c(q, dq) = Mdot dq - 1/2 d/dq (dq^T M dq), with Mdot = sum_i dM/dq_i dq_i.
template <int N, typename MassOf>
Eigen::Matrix<double, N, 1> VelocityProductByDifferences(const MassOf& mass_of,
                                                         const Eigen::Matrix<double, N, 1>& q,
                                                         const Eigen::Matrix<double, N, 1>& dq) {
  const double h = 1e-5;
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  Mat mdot = Mat::Zero();
  Vec gradient;
  for (int i = 0; i < N; ++i) {
    const Vec e = Vec::Unit(i);
    const Mat dm = (mass_of(Vec(q + h * e)) - mass_of(Vec(q - h * e))) / (2 * h);
    mdot += dm * dq[i];
    gradient[i] = 0.5 * dq.dot(dm * dq);
  }
  return mdot * dq - gradient;
}

TEST(PlanarRigidModelTest, VelocityProductTermsSatisfyTheLagrangeEquations) {
  const PlanarRigidModel& model = Model();
  std::mt19937 rng(8);
  for (int i = 0; i < 20; ++i) {
    const PlanarVector q = RandomConfiguration(rng), dq = RandomVelocity(rng);
    const SingleSupportDynamics dyn = model.SingleSupport(q, dq);
    const PlanarVector c = dyn.bias - dyn.gravity;
    const PlanarVector fd = VelocityProductByDifferences<5>(
        [&](const PlanarVector& x) { return model.SingleSupport(x, dq).mass; }, q, dq);
    EXPECT_LT((c - fd).norm(), 1e-7 * std::max(1.0, c.norm())) << c.transpose() << "\n"
                                                               << fd.transpose();
    // Quadratic in dq: c(q, 2 dq) = 4 c(q, dq).
    const SingleSupportDynamics dyn2 = model.SingleSupport(q, 2 * dq);
    EXPECT_LT((dyn2.bias - dyn2.gravity - 4 * c).norm(), 1e-12 * std::max(1.0, c.norm()));
    // Power balance: dq^T (Mdot - 2C) dq = 0  <=>  dq^T c = 1/2 dq^T Mdot dq.
    const double h = 1e-6;
    const PlanarMatrix mdot =
        (model.SingleSupport(q + h * dq, dq).mass - model.SingleSupport(q - h * dq, dq).mass) /
        (2 * h);
    EXPECT_NEAR(dq.dot(c), 0.5 * dq.dot(mdot * dq), 1e-6 * std::max(1.0, std::abs(dq.dot(c))));

    const ExtendedVector qe = RandomExtended(rng), dqe = RandomExtendedVelocity(rng);
    const ExtendedDynamics ext = model.Extended(qe, dqe);
    const ExtendedVector ce = ext.bias - ext.gravity;
    const ExtendedVector fde = VelocityProductByDifferences<7>(
        [&](const ExtendedVector& x) { return model.Extended(x, dqe).mass; }, qe, dqe);
    EXPECT_LT((ce - fde).norm(), 1e-7 * std::max(1.0, ce.norm()));
  }
}

TEST(PlanarRigidModelTest, InputMatrixDeliversTheMotorPower) {
  const PlanarRigidModel& model = Model();
  std::mt19937 rng(9);
  for (int i = 0; i < 10; ++i) {
    const PlanarVector dq = RandomVelocity(rng);
    MotorVector u;
    u << 1.5, -2.0, 0.7, 3.1;
    const MotorVector dm = PlanarRigidModel::MotorAngles(dq);
    // Each motor: torque N u at the joint times the joint rate.
    EXPECT_NEAR(dq.dot(model.InputMatrix() * u), model.gear_ratio() * u.dot(dm), 1e-12);
    ExtendedVector dqe;
    dqe << 0.3, -0.2, dq;
    EXPECT_NEAR(dqe.dot(model.ExtendedInput() * u), model.gear_ratio() * u.dot(dm), 1e-12);
  }
}

// --- Energy conservation (u = 0) ----------------------------------------------

template <typename State, typename Derivative>
State Rk4Step(const State& x, double h, const Derivative& f) {
  const State k1 = f(x);
  const State k2 = f(State(x + 0.5 * h * k1));
  const State k3 = f(State(x + 0.5 * h * k2));
  const State k4 = f(State(x + h * k3));
  return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

TEST(PlanarRigidModelTest, FloatingModelConservesEnergyInFreeFlight) {
  const PlanarRigidModel& model = Model();
  using State = Eigen::Matrix<double, 14, 1>;
  State x;
  x << 0.0, 1.0, 0.1, 0.2, -0.3, 1.2, 0.8,  // q_e
      0.5, 1.0, 0.8, -1.5, 2.0, 1.0, -2.0;  // dq_e
  auto energy = [&](const State& s) {
    return model.ExtendedKineticEnergy(s.head<7>(), s.tail<7>()) +
           model.ExtendedPotentialEnergy(s.head<7>());
  };
  auto f = [&](const State& s) {
    State d;
    d.head<7>() = s.tail<7>();
    d.tail<7>() = model.ExtendedAcceleration(s.head<7>(), s.tail<7>(), MotorVector::Zero());
    return d;
  };
  const double e0 = energy(x);
  const double scale = model.ExtendedKineticEnergy(x.head<7>(), x.tail<7>());
  double worst = 0;
  const State x0 = x;
  for (int step = 0; step < 3000; ++step) {  // 0.3 s at 0.1 ms
    x = Rk4Step(x, 1e-4, f);
    worst = std::max(worst, std::abs(energy(x) - e0) / scale);
  }
  EXPECT_LT(worst, 1e-8);
  std::cout << "free flight: worst relative energy drift " << worst << "\n";
  // The centre of mass flies a parabola: x0 + v0 t, z0 + w0 t - g t^2 / 2.
  auto com = [&](const State& s) {
    Eigen::Vector2d p = Eigen::Vector2d::Zero(), v = Eigen::Vector2d::Zero();
    const std::vector<PlanarBodyPose> poses = model.BodyPoses(s.head<7>(), s.tail<7>());
    for (std::size_t b = 0; b < poses.size(); ++b) {
      p += model.bodies()[b].mass * poses[b].com;
      v += model.bodies()[b].mass * poses[b].com_velocity;
    }
    return std::pair(Eigen::Vector2d(p / model.total_mass()),
                     Eigen::Vector2d(v / model.total_mass()));
  };
  const auto [p0, v0] = com(x0);
  const auto [p1, v1] = com(x);
  const double t = 0.3;
  EXPECT_LT((p1 - (p0 + v0 * t + Eigen::Vector2d(0, -0.5 * model.gravity() * t * t))).norm(), 1e-9);
  EXPECT_LT((v1 - (v0 + Eigen::Vector2d(0, -model.gravity() * t))).norm(), 1e-9);
  // Something did happen inside: the joints moved.
  EXPECT_GT((x - x0).segment<5>(2).norm(), 0.1);
}

TEST(PlanarRigidModelTest, PinnedModelConservesEnergyInSingleSupport) {
  const PlanarRigidModel& model = Model();
  using State = Eigen::Matrix<double, 10, 1>;
  State x;
  x << 0.05, 0.1, -0.2, 0.9, 1.3,  // q
      0.3, -1.0, 1.5, 0.5, -0.8;   // dq
  auto energy = [&](const State& s) {
    return model.KineticEnergy(s.head<5>(), s.tail<5>()) + model.PotentialEnergy(s.head<5>());
  };
  auto f = [&](const State& s) {
    State d;
    d.head<5>() = s.tail<5>();
    d.tail<5>() = model.Acceleration(s.head<5>(), s.tail<5>(), MotorVector::Zero());
    return d;
  };
  const double e0 = energy(x);
  const double scale = model.KineticEnergy(x.head<5>(), x.tail<5>());
  double worst = 0;
  const State x0 = x;
  for (int step = 0; step < 3000; ++step) {
    x = Rk4Step(x, 1e-4, f);
    worst = std::max(worst, std::abs(energy(x) - e0) / scale);
  }
  EXPECT_LT(worst, 1e-8);
  std::cout << "single support: worst relative energy drift " << worst << "\n";
  EXPECT_GT((x - x0).head<5>().norm(), 0.1);
}

// --- Single-support solution and ground force ------------------------------------

TEST(PlanarRigidModelTest, SingleSupportAgreesWithTheConstrainedFloatingModel) {
  const PlanarRigidModel& model = Model();
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> torque(-5, 5);
  for (int i = 0; i < 30; ++i) {
    const PlanarVector q = RandomConfiguration(rng), dq = RandomVelocity(rng);
    MotorVector u;
    for (int m = 0; m < 4; ++m) u[m] = torque(rng);
    const SingleSupportSolution sol = model.SolveSingleSupport(q, dq, u);
    EXPECT_LT((sol.ddq - model.Acceleration(q, dq, u)).norm(), 1e-12 * sol.ddq.norm());
    const Eigen::Vector2d f_ext = model.GroundForceFromExtendedModel(q, dq, u);
    EXPECT_LT((sol.ground_force - f_ext).norm(), 1e-9 * f_ext.norm());
    // The force for a given acceleration is the same one.
    EXPECT_LT((model.GroundForce(q, dq, sol.ddq) - f_ext).norm(), 1e-9 * f_ext.norm());
    // The floating model with that force on the stance foot moves the same way
    // and keeps the foot still.
    ExtendedVector qe, dqe;
    model.ToExtended(q, dq, Eigen::Vector2d::Zero(), &qe, &dqe);
    const ExtendedDynamics ext = model.Extended(qe, dqe);
    const ExtendedJacobian j = model.FootJacobian(qe, FootRole::kStance);
    const ExtendedVector ddqe =
        ext.mass.llt().solve(model.ExtendedInput() * u - ext.bias + j.transpose() * f_ext);
    EXPECT_LT((ddqe.tail<5>() - sol.ddq).norm(), 1e-9 * sol.ddq.norm());
    EXPECT_LT((j * ddqe + model.FootJacobianDotTimesVelocity(qe, dqe, FootRole::kStance)).norm(),
              1e-9 * ddqe.norm());
  }
}

TEST(PlanarRigidModelTest, StandingStillTheGroundCarriesTheWeight) {
  // Hold the robot still with the torques that zero the acceleration (solvable
  // for the four actuated rows only if the underactuated row balances: choose
  // the torso pitch that puts the centre of mass over the foot).
  const PlanarRigidModel& model = Model();
  PlanarVector q;
  q << 0, 0, 0, 1.0, 1.0;
  // Find theta with the COM above the stance foot (bisection: the COM x moves
  // monotonically with the pitch near upright).
  double lo = -0.5, hi = 0.5;
  for (int it = 0; it < 100; ++it) {
    q[0] = 0.5 * (lo + hi);
    (model.CenterOfMass(q).x() > 0 ? hi : lo) = q[0];
  }
  // Gravity torques on the actuated coordinates, compensated by u: B u = G.
  const PlanarVector g = model.SingleSupport(q, PlanarVector::Zero()).gravity;
  const MotorVector u = model.InputMatrix().colPivHouseholderQr().solve(g);
  ASSERT_LT((model.InputMatrix() * u - g).norm(), 1e-9 * g.norm());
  const SingleSupportSolution sol = model.SolveSingleSupport(q, PlanarVector::Zero(), u);
  EXPECT_LT(sol.ddq.norm(), 1e-9);
  EXPECT_NEAR(sol.ground_force.x(), 0, 1e-9);
  EXPECT_NEAR(sol.ground_force.y(), model.total_mass() * model.gravity(), 1e-9);
}

// --- Impact and relabelling -----------------------------------------------------

// A touchdown configuration: both feet on the ground, knees bent alike.
PlanarVector TouchdownConfiguration(double pitch, double half_step, double knee) {
  PlanarVector q;
  q << pitch, -half_step - pitch, half_step - pitch, knee, knee;
  return q;
}

TEST(PlanarRigidModelTest, ImpactStopsTheNewStanceFootAndConservesAngularMomentum) {
  const PlanarRigidModel& model = Model();
  const PlanarRigidModel left_stance(Marlo(), {.stance_side = StanceSide::kLeft});
  std::mt19937 rng(11);
  for (int i = 0; i < 20; ++i) {
    const PlanarVector q = TouchdownConfiguration(0.1 * (i % 3 - 1), 0.2 + 0.01 * i, 1.0);
    ASSERT_NEAR(model.SwingFootPosition(q).y(), 0, 1e-12);
    PlanarVector dq = RandomVelocity(rng);
    const ImpactResult impact = model.Impact(q, dq);
    ExtendedVector qe, dqe_minus;
    model.ToExtended(q, dq, Eigen::Vector2d::Zero(), &qe, &dqe_minus);
    const ExtendedVector& dqe_plus = impact.extended_velocity;
    // J dq+ = 0 at the new stance foot.
    EXPECT_LT(model.FootVelocity(qe, dqe_plus, FootRole::kSwing).norm(), 1e-12 * dqe_minus.norm());
    // M_e (dq+ - dq-) = J^T F.
    const ExtendedMatrix me = model.Extended(qe, ExtendedVector::Zero()).mass;
    const ExtendedVector residual =
        me * (dqe_plus - dqe_minus) -
        model.FootJacobian(qe, FootRole::kSwing).transpose() * impact.impulse;
    EXPECT_LT(residual.norm(), 1e-11 * (me * dqe_minus).norm());
    // Angular momentum about the impact point is conserved; linear momentum
    // changes by the impulse.
    const Eigen::Vector2d contact = model.FootPosition(qe, FootRole::kSwing);
    const double l_minus = model.AngularMomentum(qe, dqe_minus, contact);
    const double l_plus = model.AngularMomentum(qe, dqe_plus, contact);
    EXPECT_NEAR(l_plus, l_minus, 1e-12 * std::max(1.0, std::abs(l_minus)));
    const double l_stance_minus = model.AngularMomentum(qe, dqe_minus, Eigen::Vector2d::Zero());
    const double l_stance_plus = model.AngularMomentum(qe, dqe_plus, Eigen::Vector2d::Zero());
    EXPECT_GT(std::abs(l_stance_plus - l_stance_minus), 1e-6);  // not conserved about others
    Eigen::Vector2d momentum_change = Eigen::Vector2d::Zero();
    const std::vector<PlanarBodyPose> before = model.BodyPoses(qe, dqe_minus);
    const std::vector<PlanarBodyPose> after = model.BodyPoses(qe, dqe_plus);
    for (std::size_t b = 0; b < before.size(); ++b) {
      momentum_change += model.bodies()[b].mass * (after[b].com_velocity - before[b].com_velocity);
    }
    EXPECT_LT((momentum_change - impact.impulse).norm(),
              1e-11 * std::max(1.0, impact.impulse.norm()));
    EXPECT_LT(
        (impact.lift_off_velocity - model.FootVelocity(qe, dqe_plus, FootRole::kStance)).norm(),
        1e-15);

    // Relabelling: (q+, dq+) in the other leg's model is the same physical state,
    // with the new stance foot at the old swing foot's place and at rest.
    EXPECT_EQ(impact.q, PlanarRigidModel::Relabel(q));
    EXPECT_LT((PlanarRigidModel::Relabel(impact.dq) - dqe_plus.tail<5>()).norm(), 1e-15);
    ExtendedVector qe_new, dqe_new;
    left_stance.ToExtended(impact.q, impact.dq, contact, &qe_new, &dqe_new);
    EXPECT_LT((qe_new.head<2>() - qe.head<2>()).norm(), 1e-14);
    EXPECT_LT((dqe_new.head<2>() - dqe_plus.head<2>()).norm(), 1e-12 * dqe_plus.norm());
    // For MARLO's mirror-symmetric legs both sides' models are the same.
    EXPECT_LT((left_stance.SingleSupport(impact.q, impact.dq).mass -
               model.SingleSupport(impact.q, impact.dq).mass)
                  .norm(),
              1e-12);
  }
}

TEST(PlanarRigidModelTest, RelabellingSwapsThePhysicalLegs) {
  const PlanarRigidModel& right = Model();
  const PlanarRigidModel left(Marlo(), {.stance_side = StanceSide::kLeft});
  std::mt19937 rng(12);
  for (int i = 0; i < 20; ++i) {
    const PlanarVector q = RandomConfiguration(rng);
    const PlanarVector r = PlanarRigidModel::Relabel(q);
    // Seen from the other foot: the hip and the feet swap places.
    EXPECT_LT((left.HipPosition(r) - (right.HipPosition(q) - right.SwingFootPosition(q))).norm(),
              1e-14);
    EXPECT_LT((left.SwingFootPosition(r) + right.SwingFootPosition(q)).norm(), 1e-14);
    EXPECT_EQ(PlanarRigidModel::Relabel(r), q);
  }
}

// --- Bad input --------------------------------------------------------------------

TEST(PlanarRigidModelTest, FindsTheLegsByStructureNotByName) {
  // The same robot with every name changed and the elements in another order.
  RobotDescription d = Marlo();
  auto rename = [](std::string& name) { name = "x_" + std::string(name.rbegin(), name.rend()); };
  for (Link& l : d.links) rename(l.name);
  for (Joint& j : d.joints) {
    rename(j.name);
    rename(j.parent);
    rename(j.child);
  }
  for (LoopClosure& c : d.loops) {
    rename(c.name);
    rename(c.link1);
    rename(c.link2);
  }
  for (Actuator& a : d.actuators) rename(a.joint);
  for (ContactSphere& c : d.contacts) rename(c.link);
  rename(d.root_link);
  std::reverse(d.joints.begin(), d.joints.end());
  std::reverse(d.actuators.begin(), d.actuators.end());
  const PlanarRigidModel renamed(d);
  std::mt19937 rng(13);
  for (int i = 0; i < 5; ++i) {
    const PlanarVector q = RandomConfiguration(rng), dq = RandomVelocity(rng);
    EXPECT_LT((renamed.SingleSupport(q, dq).mass - Model().SingleSupport(q, dq).mass).norm(),
              1e-12);
    EXPECT_LT((renamed.SwingFootPosition(q) - Model().SwingFootPosition(q)).norm(), 1e-15);
  }
  EXPECT_EQ(renamed.bodies()[1].name, "x_nihs_thgir");
}

TEST(PlanarRigidModelTest, RejectsNegativeGravity) {
  EXPECT_THAT([&] { PlanarRigidModel m(Marlo(), {.gravity = -9.81}); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("marlo.urdf"), HasSubstr("gravity must be finite and >= 0"))));
}

TEST(PlanarRigidModelTest, RejectsADescriptionWithoutFeet) {
  RobotDescription d = Marlo();
  d.contacts.clear();
  EXPECT_THAT([&] { PlanarRigidModel m(d); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("marlo.urdf"), HasSubstr("no <contact> sphere"))));
}

TEST(PlanarRigidModelTest, RejectsALoopThatIsNoParallelogram) {
  RobotDescription d = Marlo();
  for (LoopClosure& loop : d.loops) {
    if (loop.name == "left_four_bar_loop") loop.point2.z() = -0.45;
  }
  EXPECT_THAT([&] { PlanarRigidModel m(d); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("marlo.urdf"), HasSubstr("<loop name=\"left_four_bar_loop\">"),
                        HasSubstr("gap of"))));
}

TEST(PlanarRigidModelTest, RejectsAMissingLoop) {
  RobotDescription d = Marlo();
  d.loops.pop_back();
  EXPECT_THAT([&] { PlanarRigidModel m(d); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                                  HasSubstr("expected a <loop> joining")));
}

TEST(PlanarRigidModelTest, RejectsNonFiniteMass) {
  RobotDescription d = Marlo();
  for (Link& l : d.links) {
    if (l.name == "right_thigh") l.inertial.mass = std::nan("");
  }
  EXPECT_THAT([&] { PlanarRigidModel m(d); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("<link name=\"right_thigh\">"), HasSubstr("finite mass"),
                        HasSubstr("found mass nan"))));
}

TEST(PlanarRigidModelTest, RejectsDifferentLegActuators) {
  RobotDescription d = Marlo();
  for (Actuator& a : d.actuators) {
    if (a.name == "left_leg_b_motor") a.gear_ratio = 40;
  }
  EXPECT_THAT([&] { PlanarRigidModel m(d); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("left_leg_b_motor"), HasSubstr("share gear ratio"))));
}

TEST(PlanarRigidModelTest, RejectsAnUnactuatedLeg) {
  RobotDescription d = Marlo();
  std::erase_if(d.actuators, [](const Actuator& a) { return a.name == "right_leg_a_motor"; });
  EXPECT_THAT([&] { PlanarRigidModel m(d); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("right_hip")));
}

}  // namespace
}  // namespace marlo::plants
