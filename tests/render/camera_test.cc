#include "render/camera.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace marlo::render {
namespace {

using ::testing::HasSubstr;

TEST(CameraTest, SideCameraLooksAtTheRightSideWithWalkingGoingRight) {
  CameraOptions options;
  options.mode = CameraMode::kSide;
  const Eigen::Vector3d torso(4, 1, 0.9);
  const Camera camera = FollowCamera(options, torso, 0, 640, 480);
  EXPECT_LT(camera.eye.y(), torso.y());
  EXPECT_NEAR(camera.eye.x(), torso.x(), 1e-12);
  const auto centre = camera.ProjectToPixel(camera.target);
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 320, 1e-9);
  EXPECT_NEAR(centre->y(), 240, 1e-9);
  const auto ahead = camera.ProjectToPixel(camera.target + Eigen::Vector3d(0.5, 0, 0));
  const auto above = camera.ProjectToPixel(camera.target + Eigen::Vector3d(0, 0, 0.5));
  ASSERT_TRUE(ahead && above);
  EXPECT_GT(ahead->x(), 330);
  EXPECT_LT(above->y(), 230);
  EXPECT_FALSE(camera.ProjectToPixel(camera.eye - Eigen::Vector3d(0, 1, 0)));  // behind
}

TEST(CameraTest, FrontAndOrbitCamerasPlaceTheEyeAroundTheTarget) {
  CameraOptions options;
  options.mode = CameraMode::kFront;
  options.distance = 2;
  options.height = 0.3;
  const Camera front = FollowCamera(options, Eigen::Vector3d::Zero(), 0, 100, 100);
  EXPECT_TRUE(front.eye.isApprox(Eigen::Vector3d(2, 0, 0.3 + options.target_height)));
  options.mode = CameraMode::kOrbit;
  options.orbit_period = 8;
  const Camera quarter = FollowCamera(options, Eigen::Vector3d::Zero(), 2, 100, 100);
  EXPECT_NEAR(quarter.eye.x(), 2, 1e-12);  // a quarter turn from the side view is the front
  EXPECT_NEAR(quarter.eye.y(), 0, 1e-12);
}

TEST(CameraTest, ProjectionMatchesTheFieldOfView) {
  Camera camera;
  camera.eye = Eigen::Vector3d(0, -2, 0);
  camera.target = Eigen::Vector3d::Zero();
  camera.field_of_view_deg = 90;
  camera.width = 200;
  camera.height = 100;
  // At 2 m with a 90 degree vertical field the top edge is 2 m up.
  const auto top = camera.ProjectToPixel(Eigen::Vector3d(0, 0, 2));
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->y(), 0, 1e-9);
  const auto right = camera.ProjectToPixel(Eigen::Vector3d(4, 0, 0));
  ASSERT_TRUE(right);
  EXPECT_NEAR(right->x(), 200, 1e-9);
}

TEST(CameraTest, RejectsUnknownModesAndBadOptions) {
  EXPECT_EQ(ParseCameraMode("orbit"), CameraMode::kOrbit);
  EXPECT_EQ(CameraModeName(CameraMode::kFront), "front");
  EXPECT_THAT([] { ParseCameraMode("top"); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("camera mode 'top' is unknown; expected side, front or orbit")));
  CameraOptions options;
  options.field_of_view_deg = 200;
  EXPECT_THAT([&] { options.Validate(); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                               HasSubstr("field_of_view_deg is 200")));
}

}  // namespace
}  // namespace marlo::render
