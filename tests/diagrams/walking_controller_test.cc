#include "diagrams/walking_controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "systems/controllers/gait_supervisor.h"
#include "systems/controllers/hzd_tracker.h"
#include "systems/estimators/state_estimator.h"

namespace marlo::diagrams {
namespace {

const std::filesystem::path kModels = std::filesystem::path(MARLO_SOURCE_DIR) / "models";

WalkingControllerConfig Config(bool planar) {
  WalkingControllerConfig config;
  config.urdf = kModels / "marlo/marlo.urdf";
  config.policy = kModels / "gaits/train_periodic.jsonl";
  config.planar = planar;
  return config;
}

// The gaits' step duration reaches every block from the one config field.
TEST(WalkingControllerTest, EveryBlockTakesTheStepDurationFromTheConfig) {
  WalkingControllerConfig config = Config(/*planar=*/false);
  config.step_duration = 0.4;
  config.lateral.step_duration = 0.2;  // overridden: the config's is the one
  const auto diagram = MakeWalkingController(config);
  EXPECT_EQ(dynamic_cast<const systems::StateEstimator&>(diagram->GetSubsystemByName("estimator"))
                .config()
                .step_duration,
            0.4);
  EXPECT_EQ(dynamic_cast<const systems::GaitSupervisor&>(diagram->GetSubsystemByName("supervisor"))
                .config()
                .step_duration,
            0.4);
  EXPECT_EQ(dynamic_cast<const systems::HzdTracker&>(diagram->GetSubsystemByName("tracker"))
                .config()
                .step_duration,
            0.4);
  EXPECT_EQ(dynamic_cast<const systems::LateralFootPlacement&>(
                diagram->GetSubsystemByName("lateral_foot_placement"))
                .config()
                .step_duration,
            0.4);
  EXPECT_EQ(WalkingControllerConfig{}.step_duration, gait::kStepDuration);
}

// The heading feedback is the 3D controller's; the planar one has none.
TEST(WalkingControllerTest, HeadingFeedbackOnlyIn3D) {
  const auto heading_gain = [](bool planar) {
    const auto diagram = MakeWalkingController(Config(planar));
    return dynamic_cast<const systems::HzdTracker&>(diagram->GetSubsystemByName("tracker"))
        .config()
        .heading_gain;
  };
  EXPECT_EQ(heading_gain(true), 0.0);
  EXPECT_EQ(heading_gain(false), WalkingControllerConfig{}.heading_gain);
  EXPECT_GT(WalkingControllerConfig{}.heading_gain, 0.0);
}

TEST(WalkingControllerTest, ExportsTheSamePortsWithWhateverPlant) {
  for (bool planar : {true, false}) {
    SCOPED_TRACE(planar ? "planar" : "3D");
    const auto diagram = MakeWalkingController(Config(planar));
    EXPECT_EQ(diagram->num_input_ports(), 2);
    EXPECT_NO_THROW(diagram->GetInputPort("sensors"));
    EXPECT_NO_THROW(diagram->GetInputPort("command"));
    for (const char* name : {"motor_torque", "control_state", "supervisor_status", "tracking_error",
                             "policy_status"}) {
      EXPECT_NO_THROW(diagram->GetOutputPort(name)) << name;
    }
    EXPECT_EQ(diagram->num_output_ports(), 5);
  }
}

TEST(WalkingControllerTest, RefusesABadStepDuration) {
  WalkingControllerConfig config = Config(true);
  config.step_duration = std::nan("");
  EXPECT_THAT([&] { MakeWalkingController(config); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("step_duration must be positive and finite, got nan")));
}

}  // namespace
}  // namespace marlo::diagrams
