#include "render/offscreen_renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/render/test_files.h"

namespace marlo::render {
namespace {

using ::testing::HasSubstr;

constexpr int kWidth = 240;
constexpr int kHeight = 180;

// A two-link test robot: a red box and a blue cylinder, each drawn where the
// frame puts it (no joints are needed: the renderer takes link poses).
plants::RobotDescription TestRobot() {
  plants::RobotDescription robot;
  robot.name = "test_robot";
  robot.root_link = "body";
  plants::Link body;
  body.name = "body";
  plants::VisualShape box;
  box.kind = plants::VisualShape::Kind::kBox;
  box.size = Eigen::Vector3d(0.3, 0.3, 0.3);
  box.rgba = Eigen::Vector4d(0.9, 0.1, 0.1, 1);
  body.visuals.push_back(box);
  plants::Link pole;
  pole.name = "pole";
  plants::VisualShape cylinder;
  cylinder.kind = plants::VisualShape::Kind::kCylinder;
  cylinder.size = Eigen::Vector3d(0.05, 0.6, 0);
  cylinder.origin.translation() = Eigen::Vector3d(0, 0, 0.3);
  cylinder.rgba = Eigen::Vector4d(0.1, 0.2, 0.9, 1);
  pole.visuals.push_back(cylinder);
  robot.links = {body, pole};
  return robot;
}

bool IsRed(const Rgb& c) { return c[0] > 100 && c[0] > 2 * c[1] && c[0] > 2 * c[2]; }
bool IsBlue(const Rgb& c) { return c[2] > 100 && c[2] > 2 * c[0] && c[2] > 2 * c[1]; }

int Count(const Image& image, bool (*predicate)(const Rgb&)) {
  int count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) count += predicate(image.pixel(x, y)) ? 1 : 0;
  }
  return count;
}

Rgb PixelAt(const Image& image, const Eigen::Vector2d& pixel) {
  return image.pixel(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
}

double Brightness(const Rgb& c) { return (c[0] + c[1] + c[2]) / 3.0; }

Eigen::Isometry3d At(const Eigen::Vector3d& position,
                     const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation;
  pose.translation() = position;
  return pose;
}

HeightFunction FlatGround() {
  return [](double, double) { return 0.0; };
}

RenderOptions SmallOptions() {
  RenderOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.overlay = false;
  return options;
}

// The box sits off-centre and the cylinder lies along x (rotated about y),
// so link poses, shape origins, the projection and the row order all matter.
SceneFrame KnownPose() {
  SceneFrame frame;
  frame.torso_pose = At({0, 0, 1});
  frame.link_poses["body"] = At({0.5, 0, 1.2});
  frame.link_poses["pole"] =
      At({-0.9, 0, 0.7},
         Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix());
  return frame;
}

TEST(OffscreenRendererTest, LinkPixelsAppearWhereTheCameraProjectionPutsThem) {
  OffscreenRenderer renderer(TestRobot(), FlatGround(), SmallOptions());
  const SceneFrame frame = KnownPose();
  const Image image = renderer.Render(frame);
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  const Camera camera = renderer.CameraFor(frame);

  // The centre of the box face that looks at the side camera (-y).
  const auto box_face =
      camera.ProjectToPixel(frame.link_poses.at("body") * Eigen::Vector3d(0, -0.15, 0));
  ASSERT_TRUE(box_face);
  EXPECT_TRUE(IsRed(PixelAt(image, *box_face)))
      << "pixel " << box_face->transpose() << " is not the box's red";
  // The point on the cylinder's surface nearest the camera, through its
  // visual origin (0.3 m along its axis).
  const auto pole_face =
      camera.ProjectToPixel(frame.link_poses.at("pole") * Eigen::Vector3d(-0.04, -0.05, 0.3));
  ASSERT_TRUE(pole_face);
  EXPECT_TRUE(IsBlue(PixelAt(image, *pole_face)))
      << "pixel " << pole_face->transpose() << " is not the cylinder's blue";
  // The box is up and right of the image centre, the pole down and left:
  // rows are not flipped.
  EXPECT_GT(box_face->x(), kWidth / 2);
  EXPECT_LT(box_face->y(), kHeight / 2);
  EXPECT_LT(pole_face->x(), kWidth / 2);
  // Mirrored positions hold no robot colour.
  const auto mirrored = camera.ProjectToPixel(Eigen::Vector3d(-0.5, -0.15, 1.2));
  ASSERT_TRUE(mirrored);
  EXPECT_FALSE(IsRed(PixelAt(image, *mirrored)));
  // The box covers about (0.3 m x pixels per metre)^2 pixels.
  const double metres_per_pixel =
      2 * (camera.eye - camera.target).norm() * std::tan(22.5 * std::numbers::pi / 180) / kHeight;
  const double expected_area = std::pow(0.3 / metres_per_pixel, 2);
  EXPECT_NEAR(Count(image, IsRed), expected_area, 0.35 * expected_area);
}

TEST(OffscreenRendererTest, MultisamplingKeepsThePixelsInPlace) {
  RenderOptions options = SmallOptions();
  options.msaa_samples = 4;
  OffscreenRenderer renderer(TestRobot(), FlatGround(), options);
  const SceneFrame frame = KnownPose();
  const Image image = renderer.Render(frame);
  const auto box_face = renderer.CameraFor(frame).ProjectToPixel(frame.link_poses.at("body") *
                                                                 Eigen::Vector3d(0, -0.15, 0));
  ASSERT_TRUE(box_face);
  EXPECT_TRUE(IsRed(PixelAt(image, *box_face)));
}

TEST(OffscreenRendererTest, AnEmptySceneHasNoRobotColour) {
  OffscreenRenderer no_terrain(TestRobot(), nullptr, SmallOptions());
  SceneFrame empty;
  empty.torso_pose = At({0, 0, 1});
  const Image sky = no_terrain.Render(empty);
  EXPECT_EQ(Count(sky, IsRed), 0);
  EXPECT_EQ(Count(sky, IsBlue), 0);
  // With nothing in it the picture is the sky colour everywhere.
  const Rgb sky_colour = sky.pixel(0, 0);
  EXPECT_EQ(sky.pixel(kWidth / 2, kHeight / 2), sky_colour);
  EXPECT_EQ(sky.pixel(kWidth - 1, kHeight - 1), sky_colour);

  OffscreenRenderer with_terrain(TestRobot(), FlatGround(), SmallOptions());
  const Image ground = with_terrain.Render(empty);
  EXPECT_EQ(Count(ground, IsRed), 0);
  EXPECT_EQ(Count(ground, IsBlue), 0);
  // The ground at the robot's feet is terrain, not sky.
  const auto foot = with_terrain.CameraFor(empty).ProjectToPixel(Eigen::Vector3d(0, 0.3, 0));
  ASSERT_TRUE(foot);
  EXPECT_NE(PixelAt(ground, *foot), sky_colour);
}

TEST(OffscreenRendererTest, TheRobotCastsAShadowAlongTheLight) {
  RenderOptions options = SmallOptions();
  options.light_direction = Eigen::Vector3d(0.35, 0.45, -1.0);
  OffscreenRenderer renderer(TestRobot(), FlatGround(), options);
  SceneFrame frame;
  frame.torso_pose = At({0, 0, 0.5});
  const Image without_robot = renderer.Render(frame);
  frame.link_poses["body"] = At({0, 0, 0.5});
  const Image with_robot = renderer.Render(frame);
  // Follow the light ray through the box centre down to the ground.
  const Eigen::Vector3d shadow_centre(0.5 * 0.35, 0.5 * 0.45, 0);
  const auto shadow = renderer.CameraFor(frame).ProjectToPixel(shadow_centre);
  ASSERT_TRUE(shadow);
  EXPECT_LT(Brightness(PixelAt(with_robot, *shadow)),
            0.8 * Brightness(PixelAt(without_robot, *shadow)));
  // Far from the shadow the ground is unchanged.
  const auto away = renderer.CameraFor(frame).ProjectToPixel(Eigen::Vector3d(-1.0, 0.5, 0));
  ASSERT_TRUE(away);
  EXPECT_EQ(PixelAt(with_robot, *away), PixelAt(without_robot, *away));

  options.shadows = false;
  OffscreenRenderer unshadowed(TestRobot(), FlatGround(), options);
  const Image no_shadow = unshadowed.Render(frame);
  EXPECT_GT(Brightness(PixelAt(no_shadow, *shadow)), Brightness(PixelAt(with_robot, *shadow)));
}

TEST(OffscreenRendererTest, FramesHaveTheRequestedSizeOddOrEven) {
  for (const auto& [width, height] : {std::pair{321, 243}, std::pair{64, 48}}) {
    RenderOptions options = SmallOptions();
    options.width = width;
    options.height = height;
    OffscreenRenderer renderer(TestRobot(), FlatGround(), options);
    const Image image = renderer.Render(KnownPose());
    EXPECT_EQ(image.width, width);
    EXPECT_EQ(image.height, height);
    EXPECT_EQ(image.rgb.size(), static_cast<std::size_t>(width) * height * 3);
  }
}

TEST(OffscreenRendererTest, TheOverlayWritesTextInTheTopLeftCorner) {
  RenderOptions options = SmallOptions();
  OffscreenRenderer plain(TestRobot(), nullptr, options);
  options.overlay = true;
  OffscreenRenderer overlaid(TestRobot(), nullptr, options);
  SceneFrame frame;
  frame.time = 1.5;
  frame.commanded_speed = 0.5;
  frame.measured_speed = 0.45;
  const Image a = plain.Render(frame);
  const Image b = overlaid.Render(frame);
  int white = 0, changed_outside = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (b.pixel(x, y) == Rgb{255, 255, 255}) ++white;
      if (a.pixel(x, y) != b.pixel(x, y) && (x > kWidth * 3 / 4 || y > kHeight / 2)) {
        ++changed_outside;
      }
    }
  }
  EXPECT_GT(white, 100);
  EXPECT_EQ(changed_outside, 0);
}

TEST(OffscreenRendererTest, RejectsNonFinitePosesAndUnsupportedMeshes) {
  OffscreenRenderer renderer(TestRobot(), nullptr, SmallOptions());
  SceneFrame frame = KnownPose();
  frame.link_poses["pole"].translation().x() = std::nan("");
  EXPECT_THAT([&] { renderer.Render(frame); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("the pose of link 'pole' is not finite")));

  frame = KnownPose();
  frame.link_poses["pol"] = Eigen::Isometry3d::Identity();
  EXPECT_THAT([&] { renderer.Render(frame); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("the frame poses link 'pol', which robot 'test_robot' does not have")));

  const auto folder = testing::FreshTestFolder();
  plants::RobotDescription robot = TestRobot();
  plants::VisualShape mesh;
  mesh.kind = plants::VisualShape::Kind::kMesh;
  mesh.mesh_file = (folder / "shell.dae").string();
  robot.links[1].visuals.push_back(mesh);
  EXPECT_THAT([&] { OffscreenRenderer(robot, nullptr, SmallOptions()); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("link 'pole' visual 1: mesh file " + mesh.mesh_file + " is not STL")));
  robot.links[1].visuals.back().mesh_file = (folder / "missing.stl").string();
  EXPECT_THAT(
      [&] { OffscreenRenderer(robot, nullptr, SmallOptions()); },
      ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("link 'pole' visual 1: STL file")));
  RenderOptions bad = SmallOptions();
  bad.msaa_samples = 3;
  EXPECT_THAT([&] { OffscreenRenderer(TestRobot(), nullptr, bad); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("msaa_samples is 3")));
}

// A mesh the loader did not find is drawn as a placeholder cube, and said.
TEST(OffscreenRendererTest, DrawsAMissingMeshAsAPlaceholderAndSaysSo) {
  plants::RobotDescription robot = TestRobot();
  plants::VisualShape mesh;
  mesh.kind = plants::VisualShape::Kind::kMesh;
  mesh.mesh_file = "package://absent_description/meshes/pole.dae";
  mesh.mesh_missing = true;
  robot.links[1].visuals.push_back(mesh);
  OffscreenRenderer renderer(robot, nullptr, SmallOptions());
  ASSERT_EQ(renderer.warnings().size(), 1u);
  EXPECT_THAT(renderer.warnings()[0],
              HasSubstr("link 'pole' visual 1: mesh \"package://absent_description/meshes/"
                        "pole.dae\" was not found; drawn as a placeholder cube"));
  EXPECT_TRUE(OffscreenRenderer(TestRobot(), nullptr, SmallOptions()).warnings().empty());
}

TEST(OffscreenRendererTest, DrawsStlMeshVisuals) {
  const auto folder = testing::FreshTestFolder();
  // A tetrahedron-like fan of two triangles facing the side camera.
  testing::WriteText(folder / "plate.stl",
                     "solid plate\n"
                     "facet normal 0 -1 0\nouter loop\n"
                     "vertex -0.2 0 -0.2\nvertex 0.2 0 -0.2\nvertex 0.2 0 0.2\n"
                     "endloop\nendfacet\n"
                     "facet normal 0 -1 0\nouter loop\n"
                     "vertex -0.2 0 -0.2\nvertex 0.2 0 0.2\nvertex -0.2 0 0.2\n"
                     "endloop\nendfacet\nendsolid plate\n");
  plants::RobotDescription robot;
  plants::Link plate;
  plate.name = "plate";
  plants::VisualShape shape;
  shape.kind = plants::VisualShape::Kind::kMesh;
  shape.mesh_file = (folder / "plate.stl").string();
  shape.size = Eigen::Vector3d(1, 1, 1);
  shape.rgba = Eigen::Vector4d(0.9, 0.1, 0.1, 1);
  plate.visuals.push_back(shape);
  robot.links = {plate};
  OffscreenRenderer renderer(robot, nullptr, SmallOptions());
  SceneFrame frame;
  frame.torso_pose = At({0, 0, 1});
  frame.link_poses["plate"] = At({0, 0, 0.8});
  const Image image = renderer.Render(frame);
  const auto centre = renderer.CameraFor(frame).ProjectToPixel(Eigen::Vector3d(0, 0, 0.8));
  ASSERT_TRUE(centre);
  EXPECT_TRUE(IsRed(PixelAt(image, *centre)));
}

}  // namespace
}  // namespace marlo::render
