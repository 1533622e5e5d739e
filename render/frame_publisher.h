#pragma once
// FramePublisher: a renderer inside a diagram. It draws the robot from the
// plant's ground truth at a fixed frame rate and hands each frame to a sink
// (a video writer, a PNG writer, a test).
//
//                      +----------------+
//  ground_truth -----> | FramePublisher |   publishes one frame every 1/fps s
//  (MarloGroundTruth)  +----------------+
//
// The OpenGL context is the block's resource, like a file handle: every
// context of the diagram renders through it, in publish order.

#include <functional>
#include <memory>

#include "plants/model/robot_description.h"
#include "plants/terrain/terrain.h"
#include "render/image.h"
#include "render/render_options.h"
#include "systems/framework/leaf_system.h"

namespace marlo::render {

class OffscreenRenderer;

class FramePublisher final : public systems::LeafSystem {
 public:
  using FrameSink = std::function<void(double time, const Image& frame)>;
  // Throws std::invalid_argument for fps <= 0, a null sink or bad options.
  FramePublisher(const plants::RobotDescription& robot, const plants::Terrain& terrain,
                 const RenderOptions& options, double fps, FrameSink sink,
                 std::string name = "renderer");
  ~FramePublisher() override;

 private:
  void Publish(const systems::Context& context) const;
  plants::RobotDescription robot_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  FrameSink sink_;
};

}  // namespace marlo::render
