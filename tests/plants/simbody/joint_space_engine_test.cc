#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "plants/model/marlo_kinematics.h"
#include "plants/model/urdf_loader.h"
#include "plants/simbody/marlo_multibody.h"
#include "plants/terrain/terrain.h"
#include "tests/plants/common/test_robots.h"

namespace marlo::plants {
namespace {

using systems::kNumMotors;
using Torques = std::array<double, kNumMotors>;

using testing::Marlo;

MarloPlantOptions Options(bool planar, PlantEngine engine) {
  MarloPlantOptions o;
  o.planar = planar;
  o.engine = engine;
  return o;
}

MarloPose MovingPose(const MarloMultibody& robot, bool planar) {
  MarloPose pose = robot.StandingPose(0.85);
  pose.motor_angle = {-0.3, 0.6, planar ? 0.0 : -0.1, -0.5, 0.2, planar ? 0.0 : 0.05};
  pose.motor_rate = {0.7, -1.1, planar ? 0.0 : 0.4, -0.3, 0.9, planar ? 0.0 : -0.6};
  if (planar) {
    pose.torso_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
    pose.torso_angular_velocity = {0, 0.8, 0};
    pose.torso_linear_velocity = {0.6, 0, -0.2};
  } else {
    pose.torso_orientation =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d(0.3, 1, 0.2).normalized()));
    pose.torso_angular_velocity = {0.3, 0.8, -0.4};
    pose.torso_linear_velocity = {0.6, 0.1, -0.2};
  }
  pose.torso_position.z() += 0.05;
  return pose;
}

void ExpectSameTruth(const MarloGroundTruth& a, const MarloGroundTruth& b, double tol,
                     const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_NEAR((a.pose.torso_position - b.pose.torso_position).norm(), 0, tol);
  EXPECT_NEAR(a.pose.torso_orientation.angularDistance(b.pose.torso_orientation), 0, tol);
  EXPECT_NEAR((a.pose.torso_linear_velocity - b.pose.torso_linear_velocity).norm(), 0, 10 * tol);
  EXPECT_NEAR((a.pose.torso_angular_velocity - b.pose.torso_angular_velocity).norm(), 0, 10 * tol);
  for (int m = 0; m < kNumMotors; ++m) {
    EXPECT_NEAR(a.pose.motor_angle[m], b.pose.motor_angle[m], tol) << m;
    EXPECT_NEAR(a.pose.motor_rate[m], b.pose.motor_rate[m], 10 * tol) << m;
  }
  EXPECT_NEAR(a.kinetic_energy, b.kinetic_energy, 1e3 * tol);
  EXPECT_NEAR(a.potential_energy, b.potential_energy, 1e3 * tol);
  for (int leg = 0; leg < 2; ++leg) {
    EXPECT_NEAR((a.foot_position[leg] - b.foot_position[leg]).norm(), 0, tol);
    EXPECT_NEAR((a.foot_contact_force[leg] - b.foot_contact_force[leg]).norm(), 0, 1e4 * tol);
  }
}

// The terrains of the plant: flat, a 10 degree slope, the Wave Field
// (walking and lateral waves: the ground tilts sideways, so the spin friction
// acts even on the planar plant) and random blocks.
std::vector<std::pair<std::string, Terrain>> Terrains() {
  SlopeTerrain slope;
  slope.angle_deg = 10;
  slope.whole_plane = true;
  WaveFieldTerrain wave;
  wave.amplitude_x = 0.03;
  wave.amplitude_y = 0.04;
  wave.wavelength_y = 1.5;
  RandomBlocksTerrain blocks;
  blocks.max_height = 0.03;
  blocks.block_length = 0.1;
  blocks.start = -0.05;  // block edges under the feet
  return {{"flat", Terrain::Flat()},
          {"slope", Terrain::Slope(slope)},
          {"wave field", Terrain::WaveField(wave)},
          {"random blocks", Terrain::RandomBlocks(blocks)}};
}

class JointSpaceEngineTest : public ::testing::TestWithParam<bool> {};
INSTANTIATE_TEST_SUITE_P(PlanarAnd3D, JointSpaceEngineTest, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Planar" : "ThreeD"; });

// The same model, contact law and integrator as the Simbody engine: the two
// agree to rounding, in flight, on the ground, pushed, on every terrain.
TEST_P(JointSpaceEngineTest, AgreesWithSimbodyOnEveryTerrain) {
  const bool planar = GetParam();
  for (const auto& [name, terrain] : Terrains()) {
    for (const bool contact : {false, true}) {
      SCOPED_TRACE(name + (contact ? ", contact" : ", flight"));
      MarloPlantOptions simbody_options = Options(planar, PlantEngine::kSimbody);
      simbody_options.contact_enabled = contact;
      MarloPlantOptions joint_options = Options(planar, PlantEngine::kJointSpace);
      joint_options.contact_enabled = contact;
      MarloMultibody simbody(Marlo(), terrain, simbody_options);
      MarloMultibody joint(Marlo(), terrain, joint_options);
      const MarloPose pose = MovingPose(simbody, planar);
      simbody.SetPose(pose);
      joint.SetPose(pose);
      ExpectSameTruth(simbody.GroundTruth(), joint.GroundTruth(), 1e-12, "at the start");
      int touchdowns = 0;
      for (int k = 0; k < 300; ++k) {
        const double t = simbody.time();
        const Torques tau = {std::sin(9 * t),  -2, planar ? 0 : 0.5 * std::cos(4 * t), 0.5, 1.5,
                             planar ? 0 : -0.3};
        const Eigen::Vector3d push(20, planar ? 0 : 5 * std::sin(3 * t), 0);
        simbody.Advance(1e-3, tau, push);
        joint.Advance(1e-3, tau, push);
        touchdowns += simbody.GroundTruth().foot_in_contact[0] ? 1 : 0;
      }
      if (contact) {
        EXPECT_GT(touchdowns, 50);  // the feet did land
      }
      ExpectSameTruth(simbody.GroundTruth(), joint.GroundTruth(), 1e-10, "after 0.3 s");
    }
  }
}

// The joint stops, on an independent coordinate (a hip) and on a dependent
// one (the four-bar hinge, q_B - q_A, closed by the loop): the same law on
// both engines, in flight so that only the stops act.
TEST_P(JointSpaceEngineTest, JointStopsAgreeWithSimbody) {
  const bool planar = GetParam();
  MarloPlantOptions a = Options(planar, PlantEngine::kSimbody);
  MarloPlantOptions b = Options(planar, PlantEngine::kJointSpace);
  a.contact_enabled = b.contact_enabled = false;
  MarloMultibody simbody(Marlo(), Terrain::Flat(), a);
  MarloMultibody joint(Marlo(), Terrain::Flat(), b);
  MarloPose pose = simbody.StandingPose(0.9);
  // Right knee at 0.5 rad, closing towards its 0.445 rad stop; right hip at
  // 0.1 rad, opening towards its 0.13 rad stop.
  pose.motor_angle[systems::kRightMotorA] = -0.25;
  pose.motor_angle[systems::kRightMotorB] = 0.25;
  pose.motor_rate[systems::kRightMotorA] = 1.0;
  pose.motor_rate[systems::kRightMotorB] = -1.0;
  if (!planar) {
    pose.motor_angle[systems::kRightHip] = 0.1;
    pose.motor_rate[systems::kRightHip] = 1.0;
  }
  simbody.SetPose(pose);
  joint.SetPose(pose);
  double deepest_knee = 1, widest_hip = 0;
  for (int k = 0; k < 200; ++k) {
    const Torques tau = {2, -2, planar ? 0.0 : 2.0, 0, 0, 0};
    simbody.Advance(1e-3, tau);
    joint.Advance(1e-3, tau);
    const MarloGroundTruth g = joint.GroundTruth();
    deepest_knee = std::min(deepest_knee, g.pose.motor_angle[systems::kRightMotorB] -
                                              g.pose.motor_angle[systems::kRightMotorA]);
    widest_hip = std::max(widest_hip, g.pose.motor_angle[systems::kRightHip]);
  }
  EXPECT_LT(deepest_knee, 0.445);  // into the knee's stop
  if (!planar) {
    EXPECT_GT(widest_hip, 0.13);  // and the hip's
  }
  ExpectSameTruth(simbody.GroundTruth(), joint.GroundTruth(), 1e-10, "after 0.2 s at the stops");
}

// A state that overflows is an error naming the time, not NaN passed on to
// the sensors.
TEST(JointSpaceEngineErrorsTest, ANonFiniteStateIsAnError) {
  MarloMultibody robot(Marlo(), Terrain::Flat(), Options(false, PlantEngine::kJointSpace));
  MarloPose pose = robot.StandingPose(0.9);
  pose.torso_angular_velocity = {1e160, 0, 0};  // finite, but its square is not
  robot.SetPose(pose);
  try {
    robot.Advance(1e-3, Torques{});
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(std::string(e.what()),
                ::testing::HasSubstr("the joint-space engine's state became non-finite at t = "));
  }
}

// Without a push: Simbody's DiscreteForces turn a force at a body point
// into a force and a world torque when it is set, so over a period its arm
// stays that of the period's start, while this engine applies the push at the
// centre of mass where it is. The dynamics agree (one semi-explicit step per
// period evaluates at the start), the end-of-period accelerations the IMU
// reads differ by about 1e-4 m/s^2 under a 30 N push.
TEST_P(JointSpaceEngineTest, SensorsAgreeWithSimbody) {
  const bool planar = GetParam();
  MarloMultibody simbody(Marlo(), Terrain::Flat(), Options(planar, PlantEngine::kSimbody));
  MarloMultibody joint(Marlo(), Terrain::Flat(), Options(planar, PlantEngine::kJointSpace));
  const MarloPose pose = MovingPose(simbody, planar);
  simbody.SetPose(pose);
  joint.SetPose(pose);
  for (int k = 0; k < 120; ++k) {
    const Torques tau = {1, -2, planar ? 0 : 0.5, 0.5, 1.5, planar ? 0 : -0.3};
    simbody.Advance(1e-3, tau);
    joint.Advance(1e-3, tau);
  }
  const systems::MarloSensorMessage a = simbody.Sensors(), b = joint.Sensors();
  EXPECT_EQ(a.sequence, b.sequence);
  EXPECT_EQ(a.time, b.time);
  for (int m = 0; m < kNumMotors; ++m) {
    EXPECT_NEAR(a.motor_position[m], b.motor_position[m], 1e-12) << m;
    EXPECT_NEAR(a.motor_velocity[m], b.motor_velocity[m], 1e-10) << m;
  }
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a.imu_orientation[i], b.imu_orientation[i], 1e-12) << i;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a.imu_angular_velocity[i], b.imu_angular_velocity[i], 1e-10) << i;
    EXPECT_NEAR(a.imu_linear_acceleration[i], b.imu_linear_acceleration[i], 1e-7) << i;
  }
  EXPECT_GT(std::abs(a.leg_force[0]) + std::abs(a.leg_force[1]), 100.0);  // standing on them
  for (int leg = 0; leg < 2; ++leg) EXPECT_NEAR(a.leg_force[leg], b.leg_force[leg], 1e-7) << leg;
}

// The torso fixture: Simbody's orientation constraint there, a root that only
// translates here; both hold the torso upright without a force.
TEST_P(JointSpaceEngineTest, TheTorsoFixtureAgreesWithSimbodysConstraint) {
  const bool planar = GetParam();
  MarloPlantOptions a = Options(planar, PlantEngine::kSimbody);
  MarloPlantOptions b = Options(planar, PlantEngine::kJointSpace);
  a.torso_orientation_fixture = b.torso_orientation_fixture = true;
  MarloMultibody simbody(Marlo(), Terrain::Flat(), a);
  MarloMultibody joint(Marlo(), Terrain::Flat(), b);
  MarloPose pose = simbody.StandingPose(0.88, 0, 0, 0.002);
  pose.torso_linear_velocity = {0.2, 0, -0.1};
  simbody.SetPose(pose);
  joint.SetPose(pose);
  for (int k = 0; k < 300; ++k) {
    const Torques tau = {2, -1, planar ? 0 : 0.5, -1, 2, planar ? 0 : -0.5};
    simbody.Advance(1e-3, tau, Eigen::Vector3d(50, 0, 0));
    joint.Advance(1e-3, tau, Eigen::Vector3d(50, 0, 0));
  }
  const MarloGroundTruth ga = simbody.GroundTruth(), gb = joint.GroundTruth();
  ExpectSameTruth(ga, gb, 1e-10, "after 0.3 s");
  EXPECT_EQ(gb.pose.torso_orientation.angularDistance(Eigen::Quaterniond::Identity()), 0.0);
  EXPECT_EQ(gb.pose.torso_angular_velocity.norm(), 0.0);
}

}  // namespace
}  // namespace marlo::plants
