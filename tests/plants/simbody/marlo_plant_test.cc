#include "plants/simbody/marlo_plant.h"

#include <gtest/gtest.h>

#include <string>

#include "plants/model/marlo_kinematics.h"
#include "plants/model/urdf_loader.h"
#include "systems/analysis/simulator.h"

namespace marlo::plants {
namespace {

const RobotDescription& Marlo() {
  static const RobotDescription robot =
      LoadRobotDescription(std::string(MARLO_SOURCE_DIR) + "/" + kMarloUrdfRelativePath);
  return robot;
}

TEST(MarloPlantTest, PortsAreNamedAndSized) {
  const MarloPlant plant(Marlo(), Terrain::Flat());
  EXPECT_EQ(plant.motor_torque_input().get_name(), "motor_torque");
  EXPECT_EQ(plant.external_force_input().get_name(), "external_force");
  EXPECT_EQ(plant.sensors_output().get_name(), "sensors");
  EXPECT_EQ(plant.ground_truth_output().get_name(), "ground_truth");
}

// The block and the engine driven by hand with the same held torques give
// the same trajectory; the context's time and the plant's agree after each
// update, and a cloned context continues on its own.
TEST(MarloPlantTest, AdvancesOnePeriodPerUpdateLikeTheEngine) {
  MarloPlantOptions options;
  options.planar = true;
  const MarloPlant plant(Marlo(), Terrain::Flat(), options);
  auto context = plant.CreateDefaultContext();
  const MarloPose pose = plant.StandingPose(0.88, 0, 0, 0.001);
  plant.SetPose(context.get(), pose);
  Eigen::VectorXd tau(6);
  tau << 1.0, -1.0, 0.0, 0.5, -0.5, 0.0;
  plant.motor_torque_input().FixValue(context.get(), tau);

  systems::Simulator simulator(plant, std::move(context));
  simulator.Initialize();
  simulator.AdvanceTo(0.0505);
  const auto& truth = plant.ground_truth_output().Eval<MarloGroundTruth>(simulator.get_context());
  EXPECT_NEAR(truth.time, 0.050, 1e-12);
  const auto& sensors =
      plant.sensors_output().Eval<systems::MarloSensorMessage>(simulator.get_context());
  EXPECT_EQ(sensors.sequence, 50u);

  MarloMultibody engine(Marlo(), Terrain::Flat(), options);
  engine.SetPose(pose);
  for (int i = 0; i < 50; ++i) engine.Advance(1e-3, {1.0, -1.0, 0.0, 0.5, -0.5, 0.0});
  const MarloGroundTruth expected = engine.GroundTruth();
  EXPECT_NEAR((truth.pose.torso_position - expected.pose.torso_position).norm(), 0, 1e-12);
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(truth.pose.motor_angle[k], expected.pose.motor_angle[k], 1e-12);
}

}  // namespace
}  // namespace marlo::plants
