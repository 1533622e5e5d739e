// Rendering speed of MARLO walking on each terrain kind at 640x480 and
// 1280x720: renderer only (no encoding), shadows on, no anti-aliasing, the
// robot and camera moving every frame as in a replay.

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "plants/model/marlo_kinematics.h"
#include "plants/model/urdf_loader.h"
#include "plants/terrain/terrain.h"
#include "render/offscreen_renderer.h"
#include "render/robot_pose.h"
#include "render/terrain_surface.h"

namespace marlo::render {
namespace {

plants::Terrain TerrainOfKind(int kind) {
  switch (kind) {
    case 1: {
      plants::WaveFieldTerrain waves;
      waves.amplitude_x = 0.05;
      waves.wavelength_x = 2;
      waves.amplitude_y = 0.03;
      waves.wavelength_y = 3;
      return plants::Terrain::WaveField(waves);
    }
    case 2: {
      plants::RandomBlocksTerrain blocks;
      blocks.start = 0.5;
      blocks.length = 30;
      blocks.ramp_length = 0;
      return plants::Terrain::RandomBlocks(blocks);
    }
    default:
      return plants::Terrain::Flat(0);
  }
}

// A walking-like pose at time t: forward at 0.8 m/s, legs in antiphase.
SceneFrame WalkingFrame(const plants::RobotDescription& robot, double t) {
  const double phase = 2 * std::numbers::pi * t / 0.7;
  MotorAngles motors{};
  for (int leg = 0; leg < 2; ++leg) {
    const double s = std::sin(phase + leg * std::numbers::pi);
    const double knee = 0.9 + 0.25 * std::max(0.0, -std::cos(phase + leg * std::numbers::pi));
    motors[3 * leg] = 0.3 * s - knee / 2;
    motors[3 * leg + 1] = 0.3 * s + knee / 2;
  }
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
  torso.translation() = Eigen::Vector3d(0.8 * t, 0, 0.92);
  return MakeMarloSceneFrame(robot, t, torso, motors, 0.8, 0.8);
}

void BM_RenderFrame(benchmark::State& state) {
  const plants::RobotDescription robot = plants::LoadRobotDescription(
      std::filesystem::path(MARLO_SOURCE_DIR) / plants::kMarloUrdfRelativePath);
  const plants::Terrain terrain = TerrainOfKind(static_cast<int>(state.range(2)));
  RenderOptions options;
  options.width = static_cast<int>(state.range(0));
  options.height = static_cast<int>(state.range(1));
  UseTerrainSampling(terrain, &options);
  OffscreenRenderer renderer(robot, SurfaceOf(terrain), options);
  int frame = 0;
  for (auto _ : state) {
    const Image image = renderer.Render(WalkingFrame(robot, frame++ / 30.0));
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(plants::TerrainKindName(terrain.kind()));
}

BENCHMARK(BM_RenderFrame)
    ->ArgNames({"width", "height", "terrain"})
    ->ArgsProduct({{640}, {480}, {0, 1, 2}})
    ->ArgsProduct({{1280}, {720}, {0, 1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);

}  // namespace
}  // namespace marlo::render

BENCHMARK_MAIN();
