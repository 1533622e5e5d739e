#include "render/frame_publisher.h"

#include <stdexcept>

#include "plants/simbody/marlo_multibody.h"
#include "render/offscreen_renderer.h"
#include "render/robot_pose.h"
#include "render/terrain_surface.h"

namespace marlo::render {

FramePublisher::FramePublisher(const plants::RobotDescription& robot,
                               const plants::Terrain& terrain, const RenderOptions& options,
                               double fps, FrameSink sink, std::string name)
    : LeafSystem(std::move(name)), robot_(robot), sink_(std::move(sink)) {
  if (!(fps > 0)) {
    throw std::invalid_argument("FramePublisher '" + get_name() + "': fps must be positive, got " +
                                std::to_string(fps));
  }
  if (!sink_) throw std::invalid_argument("FramePublisher '" + get_name() + "': null frame sink");
  renderer_ = std::make_unique<OffscreenRenderer>(robot_, SurfaceOf(terrain), options);
  DeclareAbstractInputPort<plants::MarloGroundTruth>("ground_truth");
  DeclarePeriodicPublishEvent(1.0 / fps, 0.0, Bind(&FramePublisher::Publish));
}

FramePublisher::~FramePublisher() = default;

void FramePublisher::Publish(const systems::Context& context) const {
  const auto& truth = get_input_port(0).Eval<plants::MarloGroundTruth>(context);
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
  torso.linear() = truth.pose.torso_orientation.normalized().toRotationMatrix();
  torso.translation() = truth.pose.torso_position;
  const SceneFrame frame =
      MakeMarloSceneFrame(robot_, context.get_time(), torso, truth.pose.motor_angle);
  sink_(context.get_time(), renderer_->Render(frame));
}

}  // namespace marlo::render
