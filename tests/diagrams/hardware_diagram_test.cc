#include "diagrams/hardware_diagram.h"

#include <gtest/gtest.h>

#include "diagrams/walking_log_vector.h"
#include "plants/model/urdf_loader.h"
#include "plants/simbody/marlo_plant.h"

namespace marlo::diagrams {
namespace {

HardwareDiagramConfig Config() {
  HardwareDiagramConfig config;
  config.controller.urdf = MARLO_SOURCE_DIR "/models/marlo/marlo.urdf";
  config.controller.policy = MARLO_SOURCE_DIR "/models/gaits/train_periodic.jsonl";
  config.speed_profile = {{0.0, 0.8}};
  return config;
}

// The controller is wired to the hardware block as to the plant: the ports
// it uses have the same names, kinds, sizes and types.
TEST(HardwareDiagramTest, HardwareBlockHasThePlantsControllerPorts) {
  plants::MarloPlantOptions options;
  options.planar = true;
  const plants::MarloPlant plant(plants::LoadRobotDescription(Config().controller.urdf),
                                 plants::Terrain::Flat(), options);
  const systems::MarloHardwareIo hardware(systems::MarloHardwareIoConfig{});
  const auto same = [](const systems::PortBase& a, const systems::PortBase& b) {
    EXPECT_EQ(a.get_name(), b.get_name());
    EXPECT_EQ(a.kind(), b.kind());
    EXPECT_EQ(a.size(), b.size());
    EXPECT_EQ(a.signature().type, b.signature().type);
    EXPECT_EQ(a.element_names(), b.element_names());
  };
  same(hardware.GetInputPort("motor_torque"), plant.GetInputPort("motor_torque"));
  same(hardware.GetOutputPort("sensors"), plant.GetOutputPort("sensors"));
}

TEST(HardwareDiagramTest, BuildsWithoutTouchingTheNetwork) {
  HardwareDiagramConfig config = Config();
  config.hardware.robot = "127.0.0.1:9";  // nothing is sent before Initialize
  const HardwareDiagram hw = MakeHardwareDiagram(config);
  ASSERT_NE(hw.diagram, nullptr);
  ASSERT_NE(hw.hardware, nullptr);
  ASSERT_NE(hw.controller, nullptr);
  ASSERT_NE(hw.log, nullptr);
  EXPECT_EQ(hw.log->column_names(), WalkingLogColumns());
  EXPECT_NO_THROW(hw.diagram->GetOutputPort("hardware_status"));
  EXPECT_NO_THROW(hw.diagram->GetOutputPort("supervisor_status"));
  EXPECT_EQ(hw.diagram->num_input_ports(), 0);
}

// The controller's safe mode reaches the block as a damping request: before
// any sensor data the supervisor is not walking, so the block would damp.
// The block's motor-angle limits are the URDF's joint ranges + the margin.
TEST(HardwareDiagramTest, SafeModeRequestsDampingAndJointRangesAreChecked) {
  HardwareDiagramConfig config = Config();
  config.hardware.robot = "127.0.0.1:9";
  const HardwareDiagram hw = MakeHardwareDiagram(config);
  auto context = hw.diagram->CreateDefaultContext();
  const systems::Context& block_context = hw.diagram->GetSubsystemContext(*hw.hardware, *context);
  const auto& request =
      hw.hardware->mode_request_input().Eval<systems::CommandRequest>(block_context);
  EXPECT_EQ(request.mode, systems::CommandMode::kDamping);
  EXPECT_EQ(request.kind, "controller_safe_mode");
  EXPECT_EQ(request.reason, "supervisor: no sensor data yet");
  const systems::SensorLimits& limits = hw.hardware->config().limits;
  // right_motor_a: -1.876228946 .. 0.785398163 rad in the URDF.
  EXPECT_DOUBLE_EQ(limits.motor_position_min[systems::kRightMotorA], -1.876228946 - 0.2);
  EXPECT_DOUBLE_EQ(limits.motor_position_max[systems::kRightMotorA], 0.785398163 + 0.2);
  // right_hip_abduction: -0.28 .. 0.13.
  EXPECT_DOUBLE_EQ(limits.motor_position_min[systems::kRightHip], -0.28 - 0.2);
  EXPECT_NE(hw.hardware_log, nullptr);
}

TEST(HardwareDiagramTest, BadConfigNamesTheField) {
  HardwareDiagramConfig config = Config();
  config.hardware.period = 2e-3;
  try {
    MakeHardwareDiagram(config);
    FAIL() << "accepted a hardware period other than the controller's";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "HardwareDiagramConfig: hardware.period (0.002000 s) must equal "
                 "controller.period (0.001000 s): one command per control tick");
  }
  config = Config();
  config.speed_profile.clear();
  try {
    MakeHardwareDiagram(config);
    FAIL() << "accepted an empty speed profile";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "HardwareDiagramConfig: speed_profile needs at least one segment");
  }
}

}  // namespace
}  // namespace marlo::diagrams
