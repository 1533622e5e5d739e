#include "plants/simbody/marlo_multibody.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "plants/model/forward_kinematics.h"
#include "plants/model/marlo_kinematics.h"
#include "plants/model/urdf_loader.h"
#include "plants/terrain/terrain.h"
#include "tests/plants/common/test_robots.h"

namespace marlo::plants {
namespace {

using systems::kNumMotors;
using Torques = std::array<double, kNumMotors>;

using testing::Marlo;

MarloPlantOptions Options(bool planar, PlantEngine engine = PlantEngine::kSimbody) {
  MarloPlantOptions o;
  o.planar = planar;
  o.engine = engine;
  return o;
}

// Each plant test runs on both plants and both engines (docs/plant.md).
struct PlantCase {
  bool planar = false;
  PlantEngine engine = PlantEngine::kSimbody;
};
MarloPlantOptions Options(const PlantCase& c) { return Options(c.planar, c.engine); }

// A joint-space PD hold on the motor angles, motor side, as a 1 kHz
// controller would apply it (Michigan's gains: Kp about 30-80, Kd about 1-2).
Torques Hold(const systems::MarloSensorMessage& m, const std::array<double, kNumMotors>& target) {
  Torques tau{};
  for (int k = 0; k < kNumMotors; ++k) {
    const bool hip = k == systems::kRightHip || k == systems::kLeftHip;
    const double kp = hip ? 40.0 : 60.0, kd = hip ? 1.0 : 2.0;
    tau[k] = kp * (target[k] - m.motor_position[k]) - kd * m.motor_velocity[k];
  }
  return tau;
}

void RunHeld(MarloMultibody* robot, const MarloPose& pose, double duration) {
  const double dt = robot->options().period;
  const int n = static_cast<int>(std::round(duration / dt));
  for (int i = 0; i < n; ++i) robot->Advance(dt, Hold(robot->Sensors(), pose.motor_angle));
}

class MarloBothPlantsTest : public ::testing::TestWithParam<PlantCase> {
 protected:
  bool planar() const { return GetParam().planar; }
};
INSTANTIATE_TEST_SUITE_P(PlanarAnd3D, MarloBothPlantsTest,
                         ::testing::Values(PlantCase{false, PlantEngine::kSimbody},
                                           PlantCase{true, PlantEngine::kSimbody},
                                           PlantCase{false, PlantEngine::kJointSpace},
                                           PlantCase{true, PlantEngine::kJointSpace}),
                         [](const auto& info) {
                           return std::string(info.param.planar ? "Planar" : "ThreeD") +
                                  (info.param.engine == PlantEngine::kSimbody ? "" : "JointSpace");
                         });

TEST_P(MarloBothPlantsTest, TotalMassAndCenterOfMassEqualTheUrdfSums) {
  MarloMultibody robot(Marlo(), Terrain::Flat(), Options(GetParam()));
  MarloPose pose = robot.StandingPose(0.85);
  pose.motor_angle = {-0.3, 0.6, planar() ? 0.0 : -0.1, -0.5, 0.2, planar() ? 0.0 : 0.05};
  pose.torso_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  robot.SetPose(pose);
  const MarloGroundTruth truth = robot.GroundTruth();
  EXPECT_NEAR(truth.total_mass, Marlo().total_mass(), 1e-12);

  MarloLegAngles right{pose.motor_angle[0], pose.motor_angle[1], pose.motor_angle[2]};
  MarloLegAngles left{pose.motor_angle[3], pose.motor_angle[4], pose.motor_angle[5]};
  const auto link_poses = LinkPosesInRoot(Marlo(), TreeJointAngles(left, right));
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
  torso.linear() = pose.torso_orientation.toRotationMatrix();
  torso.translation() = pose.torso_position;
  const Eigen::Vector3d expected = torso * CenterOfMassInRoot(Marlo(), link_poses);
  EXPECT_LT((truth.center_of_mass - expected).norm(), 1e-9)
      << truth.center_of_mass.transpose() << " vs " << expected.transpose();
}

TEST_P(MarloBothPlantsTest, LegLengthAndDirectionFollowTheMotorAngles) {
  const bool planar = this->planar();
  MarloMultibody robot(Marlo(), Terrain::Flat(), Options(GetParam()));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> leg_dir(-0.5, 0.5), knee(0.6, 2.4), hip(-0.1, 0.1);
  for (int trial = 0; trial < 20; ++trial) {
    MarloPose pose = robot.StandingPose(0.9);
    double knee_angle[2], direction[2];
    for (int leg = 0; leg < 2; ++leg) {
      direction[leg] = leg_dir(rng);
      knee_angle[leg] = knee(rng);
      pose.motor_angle[3 * leg + 0] = direction[leg] - knee_angle[leg] / 2;
      pose.motor_angle[3 * leg + 1] = direction[leg] + knee_angle[leg] / 2;
      pose.motor_angle[3 * leg + 2] = planar ? 0.0 : hip(rng);
    }
    robot.SetPose(pose);
    const MarloGroundTruth truth = robot.GroundTruth();
    EXPECT_LT(truth.loop_constraint_error, 1e-8);
    for (int leg = 0; leg < 2; ++leg) {
      // Hinge-to-foot in the hip link's axes (torso upright, abduction about x).
      const Eigen::Matrix3d R_hip =
          Eigen::AngleAxisd(pose.motor_angle[3 * leg + 2], Eigen::Vector3d::UnitX())
              .toRotationMatrix();
      const Eigen::Vector3d v =
          R_hip.transpose() * (truth.foot_position[leg] - truth.hip_hinge_position[leg]);
      EXPECT_NEAR(v.norm(), std::cos(knee_angle[leg] / 2), 1e-9);
      EXPECT_NEAR(v.y(), 0, 1e-9);
      EXPECT_NEAR(std::atan2(-v.x(), -v.z()), direction[leg], 1e-9);
    }
  }
}

TEST_P(MarloBothPlantsTest, LoopsStayClosedWhileMoving) {
  // 2 s of flailing on the ground under sinusoidal torques; the 10 s figure
  // is measured in bench/plants (too slow for a unit test).
  MarloMultibody robot(Marlo(), Terrain::Flat(), Options(GetParam()));
  robot.SetPose(robot.StandingPose(0.85, 0, 0, 0.002));
  EXPECT_LT(robot.GroundTruth().loop_constraint_error, 1e-8);
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const double t = robot.time();
    const Torques tau = {3 * std::sin(7 * t),  -2 * std::cos(5 * t), 1.5 * std::sin(3 * t),
                         -3 * std::sin(6 * t), 2 * std::sin(4 * t),  -1 * std::cos(2 * t)};
    robot.Advance(1e-3, tau);
    worst = std::max(worst, robot.GroundTruth().loop_constraint_error);
  }
  EXPECT_LT(worst, 1e-6);
}

TEST_P(MarloBothPlantsTest, EnergyIsConservedInFlight) {
  MarloPlantOptions o = Options(GetParam());
  o.contact_enabled = false;
  o.joint_limits = false;
  if (GetParam().engine == PlantEngine::kSimbody) {
    o.integrator = IntegratorKind::kRungeKuttaMerson;
    o.accuracy = 1e-9;
    o.constraint_tolerance = 1e-11;
  } else {
    o.integrator = IntegratorKind::kRungeKutta4;  // fixed steps of 0.1 ms
    o.max_step = 1e-4;
  }
  MarloMultibody robot(Marlo(), Terrain::Flat(), o);
  MarloPose pose = robot.StandingPose(0.8);
  pose.torso_linear_velocity = {0.5, 0, 1.0};
  pose.torso_angular_velocity = {planar() ? 0.0 : 0.3, 0.8, planar() ? 0.0 : -0.2};
  // Knee rates small enough that no knee straightens (a singular
  // parallelogram) within the 2 s.
  pose.motor_rate = {0.5, 0.6, planar() ? 0.0 : 0.3, -0.4, -0.3, planar() ? 0.0 : -0.2};
  robot.SetPose(pose);
  const MarloGroundTruth start = robot.GroundTruth();
  ASSERT_GT(start.kinetic_energy, 5.0);
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    robot.Advance(1e-3, Torques{});
    worst = std::max(worst, std::abs(robot.GroundTruth().total_energy - start.total_energy));
  }
  char drift[64];
  std::snprintf(drift, sizeof drift, "%.3e J of %.3e J (kinetic %.3e J)", worst, start.total_energy,
                start.kinetic_energy);
  RecordProperty("energy_drift", drift);
  EXPECT_LT(worst / std::abs(start.total_energy), 1e-6)
      << "drift " << worst << " J of " << start.total_energy << " J (kinetic "
      << start.kinetic_energy << " J)";
}

TEST_P(MarloBothPlantsTest, StandsOnItsFeetWithTheTorsoFixture) {
  MarloPlantOptions o = Options(GetParam());
  o.torso_orientation_fixture = true;
  MarloMultibody robot(Marlo(), Terrain::Flat(), o);
  const MarloPose pose = robot.StandingPose(0.9);
  robot.SetPose(pose);
  RunHeld(&robot, pose, 1.5);
  const MarloGroundTruth truth = robot.GroundTruth();
  const double weight = Marlo().total_mass() * o.gravity;
  const double vertical = truth.foot_contact_force[0].z() + truth.foot_contact_force[1].z();
  EXPECT_NEAR(vertical / weight, 1.0, 0.005) << vertical << " N vs m g = " << weight << " N";
  for (int leg = 0; leg < 2; ++leg) {
    EXPECT_TRUE(truth.foot_in_contact[leg]);
    EXPECT_GT(truth.foot_penetration[leg], 0.0005);
    EXPECT_LT(truth.foot_penetration[leg], 0.005);
  }
  // The leg force estimate carries the weight, and the IMU feels 1 g up.
  const systems::MarloSensorMessage m = robot.Sensors();
  EXPECT_NEAR((m.leg_force[0] + m.leg_force[1]) / weight, 1.0, 0.01);
  EXPECT_NEAR(m.imu_linear_acceleration[2], o.gravity, 0.05);
}

// The sphere's contact patch (Hertz: radius sqrt(R d)) resists spinning about
// the normal with at most (3 pi / 16) mu f_n sqrt(R d); a turning robot feels
// it against its turn at both feet. Off, or on the planar plant (which cannot
// turn), there is none.
class MarloEnginesTest : public ::testing::TestWithParam<PlantEngine> {};
INSTANTIATE_TEST_SUITE_P(BothEngines, MarloEnginesTest,
                         ::testing::Values(PlantEngine::kSimbody, PlantEngine::kJointSpace),
                         [](const auto& info) {
                           return info.param == PlantEngine::kSimbody ? "Simbody" : "JointSpace";
                         });

// The push acts at the torso link's own centre of mass on both plants: in
// flight, from a symmetric pose, a forward push turns the planar and the 3D
// robot alike (the planar torso body also carries the hips, whose merged
// centre of mass is 0.2 m lower; pushing there turned the planar robot
// less). Measured: pitch rates 0.96568 (3D) and 0.96647 rad/s (planar)
// after 0.2 s of 100 N, 0.08 % apart (the centres of mass' velocities
// 1.1e-5 m/s apart); the old point's arm on the planar plant was 0.215 m
// shorter.
TEST_P(MarloEnginesTest, APushTurnsThePlanarAnd3DRobotsAlike) {
  std::array<MarloGroundTruth, 2> after;
  for (const bool planar : {false, true}) {
    MarloPlantOptions o = Options(planar, GetParam());
    o.contact_enabled = false;
    o.joint_limits = false;
    MarloMultibody robot(Marlo(), Terrain::Flat(), o);
    robot.SetPose(robot.StandingPose(0.8));
    for (int i = 0; i < 200; ++i) robot.Advance(1e-3, Torques{}, Eigen::Vector3d(100, 0, 0));
    after[planar] = robot.GroundTruth();
  }
  const double pitch_rate_3d = after[0].pose.torso_angular_velocity.y();
  const double pitch_rate_planar = after[1].pose.torso_angular_velocity.y();
  RecordProperty("pitch_rate_3d", std::to_string(pitch_rate_3d));
  RecordProperty("pitch_rate_planar", std::to_string(pitch_rate_planar));
  EXPECT_GT(std::abs(pitch_rate_3d), 0.5);
  EXPECT_NEAR(pitch_rate_planar, pitch_rate_3d, 5e-3 * std::abs(pitch_rate_3d))
      << "3D " << pitch_rate_3d << " rad/s, planar " << pitch_rate_planar << " rad/s";
  EXPECT_LT((after[1].center_of_mass_velocity - after[0].center_of_mass_velocity).norm(), 1e-4);
}

TEST_P(MarloEnginesTest, SpinFrictionOpposesTheFeetsTurn) {
  for (const bool spin : {true, false}) {
    MarloPlantOptions o = Options(false, GetParam());
    o.contact.spin_friction = spin;
    MarloMultibody robot(Marlo(), Terrain::Flat(), o);
    MarloPose pose = robot.StandingPose(0.9, 0, 0, 0.002);
    const double yaw_rate = 0.5;  // rad/s, the joints at rest: every link turns with it
    pose.torso_angular_velocity = Eigen::Vector3d(0, 0, yaw_rate);
    robot.SetPose(pose);
    const MarloGroundTruth g = robot.GroundTruth();
    const double radius = Marlo().contacts.at(0).radius;
    for (int leg = 0; leg < 2; ++leg) {
      SCOPED_TRACE(std::string(spin ? "spin friction" : "none") + ", leg " + std::to_string(leg));
      ASSERT_TRUE(g.foot_in_contact[leg]);
      const double f_n = g.foot_contact_force[leg].z();
      const double w = o.contact.spin_transition_rate;
      const double expected = spin ? -3 * M_PI / 16 * o.contact.friction * f_n *
                                         std::sqrt(radius * g.foot_penetration[leg]) * yaw_rate /
                                         std::sqrt(yaw_rate * yaw_rate + w * w)
                                   : 0.0;
      EXPECT_GT(f_n, 100.0);
      EXPECT_NEAR(g.foot_contact_torque[leg].z(), expected, 1e-9 * std::abs(expected) + 1e-15);
      EXPECT_EQ(g.foot_contact_torque[leg].x(), 0.0);
      EXPECT_EQ(g.foot_contact_torque[leg].y(), 0.0);
      if (spin) {
        EXPECT_LT(g.foot_contact_torque[leg].z(), -0.1);  // about a newton metre
      }
    }
  }
  MarloMultibody planar(Marlo(), Terrain::Flat(), Options(true, GetParam()));
  planar.SetPose(planar.StandingPose(0.9, 0, 0, 0.002));
  for (int leg = 0; leg < 2; ++leg) {
    EXPECT_TRUE(planar.GroundTruth().foot_in_contact[leg]);
    EXPECT_EQ(planar.GroundTruth().foot_contact_torque[leg].norm(), 0.0);
  }
}

TEST_P(MarloEnginesTest, PlanarRollYawAndLateralPositionStayExactlyZero) {
  MarloMultibody robot(Marlo(), Terrain::Flat(), Options(true, GetParam()));
  robot.SetPose(robot.StandingPose(0.85, 0, 0, 0.002));
  for (int i = 0; i < 1000; ++i) {
    const double t = robot.time();
    robot.Advance(1e-3, {4 * std::sin(9 * t), 2, 3, -4, std::cos(5 * t), -3}, {30, 40, 10});
    const MarloGroundTruth g = robot.GroundTruth();
    ASSERT_EQ(g.pose.torso_position.y(), 0.0);
    ASSERT_EQ(g.pose.torso_orientation.x(), 0.0);
    ASSERT_EQ(g.pose.torso_orientation.z(), 0.0);
    ASSERT_EQ(g.pose.torso_linear_velocity.y(), 0.0);
    ASSERT_EQ(g.pose.motor_angle[systems::kRightHip], 0.0);
    ASSERT_EQ(g.pose.motor_angle[systems::kLeftHip], 0.0);
  }
}

// A locked robot (torso fixture plus the joint hold) standing on a 10 degree
// slope: tan(10 deg) = 0.18 of its weight pulls it down the slope.
double SlideOnSlope(double friction, const PlantCase& c) {
  SlopeTerrain slope;
  slope.angle_deg = 10;
  slope.whole_plane = true;
  MarloPlantOptions o = Options(c);
  o.torso_orientation_fixture = true;
  o.contact.friction = friction;
  MarloMultibody robot(Marlo(), Terrain::Slope(slope), o);
  const MarloPose pose = robot.StandingPose(0.9, 0, 0, 0.002);
  robot.SetPose(pose);
  RunHeld(&robot, pose, 1.0);
  const Eigen::Vector3d settled = robot.GroundTruth().pose.torso_position;
  RunHeld(&robot, pose, 1.0);
  // Along the slope (the plane rises along +x).
  const Eigen::Vector3d downhill = -Eigen::Vector3d(std::cos(slope.angle_deg * M_PI / 180), 0,
                                                    std::sin(slope.angle_deg * M_PI / 180));
  return (robot.GroundTruth().pose.torso_position - settled).dot(downhill);
}

TEST_P(MarloBothPlantsTest, HoldsOnASlopeWithFrictionAndSlidesWithout) {
  const double held = SlideOnSlope(0.6, GetParam());
  const double slid = SlideOnSlope(0.1, GetParam());
  RecordProperty("slide_mu_0.6_m", std::to_string(held));
  RecordProperty("slide_mu_0.1_m", std::to_string(slid));
  EXPECT_LT(std::abs(held), 1e-4) << "moved " << held << " m in 1 s with mu = 0.6";
  EXPECT_GT(slid, 0.05) << "moved only " << slid << " m in 1 s with mu = 0.1";
}

TEST_P(MarloEnginesTest, SaturatesMotorTorques) {
  MarloMultibody robot(Marlo(), Terrain::Flat(), Options(false, GetParam()));
  robot.Advance(1e-3, {100, -100, 100, 2, -7, -3.5});
  const Torques applied = robot.AppliedMotorTorque();
  const Torques expected = {5, -5, 3, 2, -5, -3};
  for (int k = 0; k < kNumMotors; ++k) EXPECT_EQ(applied[k], expected[k]) << k;

  MarloMultibody planar(Marlo(), Terrain::Flat(), Options(true, GetParam()));
  planar.Advance(1e-3, {1, 1, 2, 1, 1, 2});
  EXPECT_EQ(planar.AppliedMotorTorque()[systems::kRightHip], 0.0);
}

TEST_P(MarloEnginesTest, StateCopiesReplayExactly) {
  MarloMultibody robot(Marlo(), Terrain::Flat(), Options(false, GetParam()));
  robot.SetPose(robot.StandingPose(0.85, 0, 0, 0.002));
  auto drive = [&](int n) {
    for (int i = 0; i < n; ++i) {
      const double t = robot.time();
      robot.Advance(1e-3, {std::sin(10 * t), 1, 0, -1, std::cos(3 * t), 0.5});
    }
  };
  drive(100);
  const MarloPlantState saved = robot.GetState();
  EXPECT_TRUE(robot.HoldsState(saved));
  drive(100);
  const MarloGroundTruth first = robot.GroundTruth();
  EXPECT_FALSE(robot.HoldsState(saved));
  MarloPlantState copy = saved;  // copies are deep and keep the revision
  robot.SetState(copy);
  EXPECT_TRUE(robot.HoldsState(saved));
  EXPECT_NEAR(robot.time(), 0.1, 1e-12);
  drive(100);
  const MarloGroundTruth second = robot.GroundTruth();
  // Simbody's not bitwise: loading a state restarts the integrator's
  // step-size history, so the replay agrees to within the integration
  // tolerance. The joint-space engine's state is all there is: bitwise.
  EXPECT_EQ(first.time, second.time);
  if (GetParam() == PlantEngine::kJointSpace) {
    EXPECT_EQ(first.pose.torso_position, second.pose.torso_position);
    EXPECT_EQ(first.pose.motor_angle, second.pose.motor_angle);
    EXPECT_EQ(first.foot_contact_force[0], second.foot_contact_force[0]);
  }
  EXPECT_LT((first.pose.torso_position - second.pose.torso_position).norm(), 1e-9);
  for (int k = 0; k < kNumMotors; ++k)
    EXPECT_NEAR(first.pose.motor_angle[k], second.pose.motor_angle[k], 1e-9) << k;
  EXPECT_THROW(robot.SetState(MarloPlantState()), std::invalid_argument);
}

template <class F>
std::string MessageOf(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(MarloMultibodyTest, RejectsBadOptionsAndInputs) {
  MarloPlantOptions o;
  o.period = 0.01;
  EXPECT_NE(MessageOf([&] {
              MarloMultibody(Marlo(), Terrain::Flat(), o);
            }).find("MarloPlantOptions.period: expected a value in [1e-4, 2e-3] s"),
            std::string::npos);
  o = {};
  o.contact.friction = -1;
  EXPECT_NE(MessageOf([&] {
              MarloMultibody(Marlo(), Terrain::Flat(), o);
            }).find("MarloPlantOptions.contact.friction"),
            std::string::npos);
  o = {};
  o.contact.spin_transition_rate = 0;
  EXPECT_NE(MessageOf([&] { MarloMultibody(Marlo(), Terrain::Flat(), o); })
                .find("MarloPlantOptions.contact.spin_transition_rate: expected a finite value > 0 "
                      "rad/s"),
            std::string::npos);
  o = {};
  o.engine = PlantEngine::kSimbody;
  o.contact.model = ContactModel::kSimbodyHalfSpace;
  WaveFieldTerrain wave;
  wave.amplitude_x = 0.05;
  EXPECT_NE(MessageOf([&] {
              MarloMultibody(Marlo(), Terrain::WaveField(wave), o);
            }).find("kSimbodyHalfSpace needs a single-plane terrain"),
            std::string::npos);

  MarloMultibody robot(Marlo(), Terrain::Flat(), Options(false, PlantEngine::kSimbody));
  EXPECT_NE(MessageOf([&] {
              robot.Advance(1e-3, {0, 0, 0, std::nan(""), 0, 0});
            }).find("motor_torque[3] (left_motor_a) must be finite"),
            std::string::npos);
  EXPECT_NE(MessageOf([&] {
              robot.Advance(1e-3, Torques{}, {0, INFINITY, 0});
            }).find("push_force[1] must be finite"),
            std::string::npos);
  EXPECT_NE(MessageOf([&] { robot.Advance(0, Torques{}); }).find("dt must be finite and > 0"),
            std::string::npos);

  MarloMultibody planar(Marlo(), Terrain::Flat(), Options(true));
  MarloPose rolled = planar.StandingPose(0.9);
  rolled.torso_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  EXPECT_NE(MessageOf([&] {
              planar.SetPose(rolled);
            }).find("(planar): the torso orientation's roll and yaw must be 0"),
            std::string::npos);

  // What the joint-space engine does not have.
  o = {};
  o.engine = PlantEngine::kJointSpace;
  o.integrator = IntegratorKind::kRungeKuttaMerson;
  EXPECT_NE(MessageOf([&] { MarloMultibody(Marlo(), Terrain::Flat(), o); })
                .find("MarloPlantOptions.integrator: the joint-space engine integrates with "
                      "semi_explicit_euler or runge_kutta4 (fixed steps), found RungeKuttaMerson"),
            std::string::npos);
  o.integrator = IntegratorKind::kSemiExplicitEuler;
  o.contact.model = ContactModel::kSimbodyHalfSpace;
  EXPECT_NE(MessageOf([&] { MarloMultibody(Marlo(), Terrain::Flat(), o); })
                .find("MarloPlantOptions.contact.model: the joint-space engine has only the "
                      "penalty terrain contact, found simbody_half_space"),
            std::string::npos);
  o.contact.model = ContactModel::kPenaltyTerrain;
  o.loops = LoopClosureModel::kPointInPlane;
  EXPECT_NE(MessageOf([&] { MarloMultibody(Marlo(), Terrain::Flat(), o); })
                .find("MarloPlantOptions.loops: the joint-space engine closes MARLO's loops as "
                      "parallelograms only"),
            std::string::npos);
  o = {};
  o.engine = PlantEngine::kSimbody;
  o.integrator = IntegratorKind::kRungeKutta4;
  EXPECT_NE(MessageOf([&] {
              MarloMultibody(Marlo(), Terrain::Flat(), o);
            }).find("MarloPlantOptions.integrator: RungeKutta4 is the joint-space engine's"),
            std::string::npos);
  // A state moves only between plants of the same engine.
  MarloMultibody joint_space(Marlo(), Terrain::Flat(), Options(false, PlantEngine::kJointSpace));
  EXPECT_NE(MessageOf([&] { joint_space.SetState(robot.GetState()); })
                .find("SetState: the state comes from a plant with other options (another "
                      "engine or another root)"),
            std::string::npos);
  EXPECT_NE(MessageOf([&] { robot.SetState(joint_space.GetState()); })
                .find("SetState: the state comes from the joint-space engine, this plant is "
                      "Simbody's"),
            std::string::npos);
  MarloMultibody joint_space_planar(Marlo(), Terrain::Flat(),
                                    Options(true, PlantEngine::kJointSpace));
  EXPECT_NE(MessageOf([&] {
              joint_space_planar.SetState(joint_space.GetState());
            }).find("another engine or another root"),
            std::string::npos);
}

}  // namespace
}  // namespace marlo::plants
