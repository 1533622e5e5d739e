#include "render/log_video.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <sstream>

#include "plants/model/marlo_kinematics.h"
#include "plants/model/urdf_loader.h"
#include "render/offscreen_renderer.h"
#include "render/robot_pose.h"
#include "render/terrain_surface.h"
#include "tests/render/test_files.h"

namespace marlo::render {
namespace {

using ::testing::HasSubstr;

plants::RobotDescription Marlo() {
  return plants::LoadRobotDescription(std::filesystem::path(MARLO_SOURCE_DIR) /
                                      plants::kMarloUrdfRelativePath);
}

// A one-second log at 100 Hz: the torso walks forward, the legs stand.
RobotLog StandingWalk() {
  std::vector<RobotLogSample> samples;
  for (int i = 0; i <= 100; ++i) {
    RobotLogSample sample;
    sample.time = i / 100.0;
    sample.base_position = Eigen::Vector3d(0.5 * sample.time, 0, 0.9);
    sample.motor_angles = {-0.45, 0.45, 0, -0.45, 0.45, 0};
    samples.push_back(sample);
  }
  return RobotLog(std::move(samples));
}

LogVideoOptions SmallVideo(const std::filesystem::path& folder) {
  LogVideoOptions options;
  options.render.width = 96;
  options.render.height = 64;
  options.fps = 10;
  options.output = folder / "walk.mp4";
  return options;
}

TEST(LogVideoTest, WritesOneFramePerFrameTimeAndTheRequestedStills) {
  if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "ffmpeg is not on PATH (Debian package 'ffmpeg')";
  }
  const auto folder = testing::FreshTestFolder();
  LogVideoOptions options = SmallVideo(folder);
  options.png_every = 5;
  int progress_calls = 0;
  options.progress = [&](int done, int total) {
    ++progress_calls;
    EXPECT_EQ(total, 11);
    EXPECT_EQ(done, progress_calls);
  };
  const plants::Terrain terrain = plants::Terrain::Flat(0);
  const LogVideoResult result = RenderLogVideo(Marlo(), &terrain, StandingWalk(), options);
  EXPECT_EQ(result.frames, 11);  // 0, 0.1, ..., 1.0 s
  EXPECT_EQ(progress_calls, 11);
  EXPECT_EQ(result.stills, (std::vector<std::filesystem::path>{folder / "walk_000000.png",
                                                               folder / "walk_000005.png",
                                                               folder / "walk_000010.png"}));
  EXPECT_EQ(testing::FolderEntries(folder),
            (std::vector<std::string>{"walk.mp4", "walk_000000.png", "walk_000005.png",
                                      "walk_000010.png"}));
}

// An interrupt (a signal handler raising the flag) ends the job after the
// frame in progress, and nothing of the video is left: no hidden partial file.
TEST(LogVideoTest, AnInterruptLeavesNoPartialFiles) {
  if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "ffmpeg is not on PATH (Debian package 'ffmpeg')";
  }
  const auto folder = testing::FreshTestFolder();
  LogVideoOptions options = SmallVideo(folder);
  std::atomic<bool> interrupt{false};
  options.interrupt = &interrupt;
  options.progress = [&](int done, int) {
    if (done == 3) interrupt.store(true);
  };
  const plants::Terrain terrain = plants::Terrain::Flat(0);
  EXPECT_THAT([&] { RenderLogVideo(Marlo(), &terrain, StandingWalk(), options); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("interrupted after 3 of 11 frames; no video written")));
  EXPECT_TRUE(testing::FolderEntries(folder).empty());
}

TEST(LogVideoTest, AFrameRateThatWouldAskForBillionsOfFramesIsRefused) {
  const auto folder = testing::FreshTestFolder();
  LogVideoOptions options = SmallVideo(folder);
  options.fps = 1e9;
  const plants::Terrain terrain = plants::Terrain::Flat(0);
  EXPECT_THAT([&] { RenderLogVideo(Marlo(), &terrain, StandingWalk(), options); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("FrameTimes: 1e+09 frames for [0, 1] s at 1e+09 fps, expected at most "
                            "1e+07 (lower the fps or the window)")));
  EXPECT_TRUE(testing::FolderEntries(folder).empty());
}

TEST(LogVideoTest, RejectsATimeWindowOutsideTheLogAndOddSizes) {
  const auto folder = testing::FreshTestFolder();
  LogVideoOptions options = SmallVideo(folder);
  options.end_time = 3;
  EXPECT_THAT([&] { RenderLogVideo(Marlo(), nullptr, StandingWalk(), options); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("time window [0, 3] s is not inside the log's [0, 1] s")));
  options = SmallVideo(folder);
  options.render.width = 95;
  EXPECT_THAT([&] { RenderLogVideo(Marlo(), nullptr, StandingWalk(), options); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("width 95 is odd")));
  EXPECT_TRUE(testing::FolderEntries(folder).empty());
}

TEST(LogVideoTest, RandomBlocksHandTheirEdgesToTheMesher) {
  plants::RandomBlocksTerrain blocks;
  blocks.start = 1;
  blocks.length = 2;
  blocks.block_length = 0.5;
  blocks.ramp_length = 0;
  const plants::Terrain terrain = plants::Terrain::RandomBlocks(blocks);
  const TerrainSurface surface = SurfaceOf(terrain);
  ASSERT_EQ(surface.steep_x_intervals.size(), terrain.StepEdges().size());
  ASSERT_FALSE(surface.steep_x_intervals.empty());
  EXPECT_DOUBLE_EQ(surface.steep_x_intervals.front().first, terrain.StepEdges().front().x);
  EXPECT_DOUBLE_EQ(surface.height(1.7, 0.3), terrain.Height(1.7, 0.3));
  EXPECT_EQ(SamplingFor(plants::Terrain::Flat(0)).spacing_x, 0.5);
}

}  // namespace
}  // namespace marlo::render

namespace marlo::render {
namespace {

bool IsOrange(const Rgb& c) { return c[0] > 100 && c[0] > 1.4 * c[1] && c[1] > 1.2 * c[2]; }

// MARLO posed from motor angles: the right hip motor disc (URDF colour
// hip_orange) shows where the side camera's projection puts it.
TEST(LogVideoTest, MarloPosedFromMotorAnglesShowsItsHipWhereProjected) {
  const plants::RobotDescription robot = Marlo();
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  options.overlay = false;
  OffscreenRenderer renderer(robot, SurfaceOf(plants::Terrain::Flat(0)), options);
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
  torso.translation() = Eigen::Vector3d(1.0, 0.2, 0.9);
  const SceneFrame frame = MakeMarloSceneFrame(robot, 0, torso, {-0.6, 0.4, 0, -0.2, 0.8, 0},
                                               std::nullopt, std::nullopt);
  const Image image = renderer.Render(frame);
  // Above the hinge on the disc's outer face (the legs hang below it).
  const Eigen::Vector3d on_disc =
      frame.link_poses.at(plants::kMarloRightLeg.hip_link) * Eigen::Vector3d(0, -0.171, 0.07);
  const auto pixel = renderer.CameraFor(frame).ProjectToPixel(on_disc);
  ASSERT_TRUE(pixel);
  const Rgb colour = image.pixel(static_cast<int>(pixel->x()), static_cast<int>(pixel->y()));
  EXPECT_TRUE(IsOrange(colour)) << "pixel " << pixel->transpose() << " is " << int{colour[0]} << " "
                                << int{colour[1]} << " " << int{colour[2]};
  // Without the robot the same pixel is not orange.
  SceneFrame empty = frame;
  empty.link_poses.clear();
  const Image ground = renderer.Render(empty);
  EXPECT_FALSE(IsOrange(ground.pixel(static_cast<int>(pixel->x()), static_cast<int>(pixel->y()))));
}

}  // namespace
}  // namespace marlo::render
