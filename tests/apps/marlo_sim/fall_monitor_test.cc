#include "apps/marlo_sim/fall_monitor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plants/model/urdf_loader.h"
#include "plants/simbody/marlo_plant.h"
#include "systems/framework/diagram_builder.h"
#include "systems/primitives/constant_vector_source.h"

namespace marlo::sim {
namespace {

using ::testing::HasSubstr;

// A planar MarloPlant alone in a diagram (zero torques), posed by hand.
class FallMonitorTest : public ::testing::Test {
 protected:
  void Build(const plants::Terrain& terrain) {
    terrain_ = terrain;
    plants::MarloPlantOptions options;
    options.planar = true;
    systems::DiagramBuilder builder("fall_monitor_test");
    plant_ = builder.AddSystem<plants::MarloPlant>(
        plants::LoadRobotDescription(std::string(MARLO_SOURCE_DIR) + "/models/marlo/marlo.urdf"),
        terrain, options);
    auto* zero =
        builder.AddSystem<systems::ConstantVectorSource>("zero_torque", Eigen::VectorXd::Zero(6));
    builder.Connect(zero->get_output_port(0), plant_->motor_torque_input());
    diagram_ = builder.Build();
    context_ = diagram_->CreateDefaultContext();
    record_ = std::make_shared<FallRecord>();
    monitor_ = MakeFallMonitor(*diagram_, *plant_, terrain_, FallCriteria{}, record_);
  }
  void Pose(const plants::MarloPose& pose) {
    plant_->SetPose(&diagram_->GetMutableSubsystemContext(*plant_, context_.get()), pose);
  }

  plants::Terrain terrain_;
  const plants::MarloPlant* plant_ = nullptr;
  std::unique_ptr<systems::Diagram> diagram_;
  std::unique_ptr<systems::Context> context_;
  std::shared_ptr<FallRecord> record_;
  systems::Monitor monitor_;
};

TEST_F(FallMonitorTest, StandingContinuesLowOrTiltedStops) {
  Build(plants::Terrain::Flat());
  const plants::MarloPose standing = plant_->StandingPose(0.9);
  Pose(standing);
  EXPECT_FALSE(monitor_(*context_).stop);
  EXPECT_FALSE(record_->fell);

  plants::MarloPose low = standing;
  low.torso_position.z() = 0.4;
  Pose(low);
  const systems::MonitorStatus fallen = monitor_(*context_);
  EXPECT_TRUE(fallen.stop);
  EXPECT_THAT(fallen.reason, HasSubstr("fall: torso 0.400 m above the terrain, below 0.550 m"));
  EXPECT_TRUE(record_->fell);
  EXPECT_THAT(record_->reason, HasSubstr("torso 0.400 m"));

  plants::MarloPose pitched = standing;
  pitched.torso_orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(70 * M_PI / 180, Eigen::Vector3d::UnitY()));
  Pose(pitched);
  EXPECT_THAT(monitor_(*context_).reason,
              HasSubstr("fall: torso pitch 70.0 deg beyond +-60.0 deg"));
}

TEST_F(FallMonitorTest, HeightCountsFromTheTerrainUnderTheTorso) {
  plants::SlopeTerrain slope;
  slope.angle_deg = -10;
  slope.start = 2;
  Build(plants::Terrain::Slope(slope));
  // Standing 3 m down a 10 deg slope: the hips are below z = 0.55 yet 0.9 m
  // above the ground under them.
  const plants::MarloPose downhill = plant_->StandingPose(0.9, 5.0);
  ASSERT_LT(downhill.torso_position.z(), 0.55);
  Pose(downhill);
  EXPECT_FALSE(monitor_(*context_).stop);
}

}  // namespace
}  // namespace marlo::sim
