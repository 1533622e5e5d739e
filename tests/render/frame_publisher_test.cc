#include "render/frame_publisher.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "plants/model/urdf_loader.h"
#include "plants/simbody/marlo_multibody.h"
#include "systems/analysis/simulator.h"
#include "systems/framework/diagram_builder.h"

namespace marlo::render {
namespace {

// A plant stand-in: MARLO standing still, as its ground truth.
class StandingTruth final : public systems::LeafSystem {
 public:
  StandingTruth() : LeafSystem("truth") {
    DeclareAbstractOutputPort<plants::MarloGroundTruth>(
        "ground_truth", plants::MarloGroundTruth{},
        [](const systems::Context&, plants::MarloGroundTruth* out) {
          out->pose.torso_position = Eigen::Vector3d(0, 0, 0.95);
          out->pose.motor_angle = {-0.4, 0.4, 0, -0.4, 0.4, 0};
        },
        systems::DirectFeedthrough::None());
  }
};

TEST(FramePublisherTest, PublishesFramesOfTheRobotAtItsRate) {
  const auto robot = plants::LoadRobotDescription(std::filesystem::path(MARLO_SOURCE_DIR) /
                                                  "models/marlo/marlo.urdf");
  RenderOptions options;
  options.width = 160;
  options.height = 120;
  options.overlay = false;  // the overlay shows the time, which changes
  std::vector<double> times;
  std::vector<Image> frames;
  systems::DiagramBuilder builder("rendered");
  auto* truth = builder.AddSystem<StandingTruth>();
  auto* renderer = builder.AddSystem<FramePublisher>(robot, plants::Terrain::Flat(), options, 10.0,
                                                     [&](double t, const Image& image) {
                                                       times.push_back(t);
                                                       frames.push_back(image);
                                                     });
  builder.Connect(truth->get_output_port(0), renderer->get_input_port(0));
  auto diagram = builder.Build();
  systems::Simulator simulator(*diagram);
  simulator.AdvanceTo(0.5);
  ASSERT_EQ(times.size(), 6u);  // 0, 0.1, ..., 0.5
  EXPECT_NEAR(times.back(), 0.5, 1e-12);
  EXPECT_EQ(frames.front().width, 160);
  EXPECT_EQ(frames.front().height, 120);
  // Two frames of a robot standing still are the same picture.
  EXPECT_EQ(frames[1].rgb, frames[2].rgb);
  EXPECT_THAT([&] { FramePublisher bad(robot, plants::Terrain::Flat(), options, 0.0, nullptr); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("fps must be positive")));
}

}  // namespace
}  // namespace marlo::render
