#include "plants/terrain/terrain.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace marlo::plants {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

// Central differences of Height, to check Gradient and Normal independently.
Eigen::Vector2d NumericGradient(const Terrain& terrain, double x, double y, double step = 1e-6) {
  return {(terrain.Height(x + step, y) - terrain.Height(x - step, y)) / (2 * step),
          (terrain.Height(x, y + step) - terrain.Height(x, y - step)) / (2 * step)};
}

void ExpectNormalMatchesFiniteDifferences(const Terrain& terrain, double x, double y) {
  const Eigen::Vector2d numeric = NumericGradient(terrain, x, y);
  EXPECT_LT((terrain.Gradient(x, y) - numeric).norm(), 1e-6) << "at " << x << ", " << y;
  const Eigen::Vector3d expected = Eigen::Vector3d(-numeric.x(), -numeric.y(), 1).normalized();
  const Eigen::Vector3d normal = terrain.Normal(x, y);
  EXPECT_NEAR(normal.norm(), 1, 1e-14);
  EXPECT_GT(normal.z(), 0);
  EXPECT_LT((normal - expected).norm(), 1e-6) << "at " << x << ", " << y;
}

TEST(TerrainTest, DefaultIsFlatAtZero) {
  const Terrain terrain;
  EXPECT_EQ(terrain.kind(), TerrainKind::kFlat);
  EXPECT_EQ(terrain.Height(3, -2), 0);
  EXPECT_TRUE(terrain.Normal(3, -2).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_EQ(Terrain::Flat(0.25).Height(-7, 1), 0.25);
}

TEST(TerrainTest, SlopeIsFlatThenRisesAtItsAngle) {
  SlopeTerrain p;
  p.angle_deg = 10;
  p.start = 2;
  p.height = 0.1;
  const Terrain terrain = Terrain::Slope(p);
  const double tan10 = std::tan(10 * kPi / 180);
  EXPECT_DOUBLE_EQ(terrain.Height(0, 0), 0.1);
  EXPECT_DOUBLE_EQ(terrain.Height(1.99, 5), 0.1);
  EXPECT_NEAR(terrain.Height(5, -3), 0.1 + tan10 * 3, 1e-15);
  EXPECT_TRUE(terrain.Normal(0, 0).isApprox(Eigen::Vector3d::UnitZ()));
  // On the slope the normal leans back against the rise, by the slope angle.
  const Eigen::Vector3d n = terrain.Normal(4, 0);
  EXPECT_NEAR(std::acos(n.z()), 10 * kPi / 180, 1e-12);
  EXPECT_LT(n.x(), 0);
  EXPECT_NEAR(n.y(), 0, 1e-15);
  for (double x : {-1.0, 1.0, 3.0, 7.5}) ExpectNormalMatchesFiniteDifferences(terrain, x, 0.3);
}

TEST(TerrainTest, DownhillSlopeAndHeading) {
  SlopeTerrain p;
  p.angle_deg = -10;
  p.heading_deg = 90;  // falls towards +y
  p.whole_plane = true;
  const Terrain terrain = Terrain::Slope(p);
  const double tan10 = std::tan(10 * kPi / 180);
  EXPECT_NEAR(terrain.Height(100, 2), -2 * tan10, 1e-14);
  EXPECT_NEAR(terrain.Height(-4, -3), 3 * tan10, 1e-14);
  ExpectNormalMatchesFiniteDifferences(terrain, 1.0, -2.0);
  EXPECT_GT(terrain.Normal(0, 0).y(), 0);
}

TEST(TerrainTest, WaveFieldMatchesItsSinusoids) {
  WaveFieldTerrain p;
  p.height = -0.02;
  p.amplitude_x = 0.05;
  p.wavelength_x = 2.0;
  p.phase_x = 0.3;
  p.amplitude_y = 0.03;
  p.wavelength_y = 1.5;
  p.phase_y = -1.0;
  p.start = 1.0;
  const Terrain terrain = Terrain::WaveField(p);
  for (double x : {1.0, 1.7, 4.2}) {
    for (double y : {-0.8, 0.0, 0.35}) {
      const double expected = -0.02 + 0.05 * std::sin(2 * kPi * (x - 1.0) / 2.0 + 0.3) +
                              0.03 * std::sin(2 * kPi * y / 1.5 - 1.0);
      EXPECT_NEAR(terrain.Height(x, y), expected, 1e-15);
      ExpectNormalMatchesFiniteDifferences(terrain, x + 1e-3, y);
    }
  }
  EXPECT_DOUBLE_EQ(terrain.Height(0.5, 0.7), -0.02);  // flat before start
}

TEST(TerrainTest, WaveFieldFadesInOverItsRamp) {
  WaveFieldTerrain p;
  p.amplitude_x = 0.05;
  p.wavelength_x = 2.0;
  p.amplitude_y = 0.04;
  p.wavelength_y = 1.0;
  p.phase_y = 0.5;
  p.start = 0;
  p.ramp_length = 1.0;
  const Terrain terrain = Terrain::WaveField(p);
  // Continuous at start and at the ramp's end, and the gradient with it.
  EXPECT_NEAR(terrain.Height(1e-9, 0.2), 0, 1e-9);
  const double full = 0.05 * std::sin(2 * kPi * 3.0 / 2.0) + 0.04 * std::sin(2 * kPi * 0.2 + 0.5);
  EXPECT_NEAR(terrain.Height(3.0, 0.2), full, 1e-15);
  for (double x : {0.1, 0.5, 0.9, 1.2}) ExpectNormalMatchesFiniteDifferences(terrain, x, 0.2);
}

RandomBlocksTerrain Blocks(std::uint64_t seed, double ramp) {
  RandomBlocksTerrain p;
  p.seed = seed;
  p.start = 1.0;
  p.length = 10.0;
  p.block_length = 0.4;
  p.max_step = 0.05;
  p.max_height = 0.08;
  p.ramp_length = ramp;
  return p;
}

TEST(TerrainTest, RandomBlocksAreDeterministicForASeed) {
  const Terrain a = Terrain::RandomBlocks(Blocks(42, 0.02));
  const Terrain b = Terrain::RandomBlocks(Blocks(42, 0.02));
  const Terrain c = Terrain::RandomBlocks(Blocks(43, 0.02));
  ASSERT_EQ(a.StepEdges().size(), 25u);
  bool differs = false;
  for (double x = -1; x < 13; x += 0.013) {
    EXPECT_EQ(a.Height(x, 0.3), b.Height(x, -7.0));  // no dependence on y
    differs = differs || a.Height(x, 0) != c.Height(x, 0);
  }
  EXPECT_TRUE(differs);
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == c);
}

TEST(TerrainTest, RandomBlocksRespectTheirBounds) {
  for (std::uint64_t seed : {1u, 2u, 3u, 99u}) {
    const Terrain terrain = Terrain::RandomBlocks(Blocks(seed, 0.0));
    const auto& edges = terrain.StepEdges();
    double previous_after = 0;
    double largest_step = 0;
    for (std::size_t i = 0; i < edges.size(); ++i) {
      EXPECT_NEAR(edges[i].x, 1.0 + 0.4 * static_cast<double>(i), 1e-12);
      EXPECT_EQ(edges[i].before, previous_after);
      EXPECT_LE(std::abs(edges[i].after - edges[i].before), 0.05 + 1e-15);
      EXPECT_LE(std::abs(edges[i].after), 0.08);
      largest_step = std::max(largest_step, std::abs(edges[i].after - edges[i].before));
      previous_after = edges[i].after;
      // Piecewise constant between edges, right-continuous at an edge.
      EXPECT_EQ(terrain.Height(edges[i].x, 0), edges[i].after);
      EXPECT_EQ(terrain.Height(edges[i].x + 0.2, 0), edges[i].after);
      EXPECT_EQ(terrain.Height(edges[i].x - 1e-9, 0), edges[i].before);
      EXPECT_TRUE(terrain.Normal(edges[i].x + 0.2, 0).isApprox(Eigen::Vector3d::UnitZ()));
    }
    EXPECT_GT(largest_step, 0.02);                         // really random steps, not a flat floor
    EXPECT_EQ(terrain.Height(0.5, 0), 0);                  // before the field
    EXPECT_EQ(terrain.Height(50, 0), edges.back().after);  // the last block continues
  }
}

TEST(TerrainTest, RandomBlockRampsAreSmooth) {
  const Terrain terrain = Terrain::RandomBlocks(Blocks(5, 0.04));
  for (const StepEdge& edge : terrain.StepEdges()) {
    EXPECT_NEAR(terrain.Height(edge.x, 0), (edge.before + edge.after) / 2, 1e-15);
    EXPECT_EQ(terrain.Height(edge.x - 0.021, 0), edge.before);
    EXPECT_EQ(terrain.Height(edge.x + 0.021, 0), edge.after);
    for (double offset : {-0.015, -0.005, 0.0, 0.012}) {
      ExpectNormalMatchesFiniteDifferences(terrain, edge.x + offset, 0);
    }
  }
}

TEST(TerrainTest, KindAccessors) {
  const Terrain terrain = Terrain::RandomBlocks(Blocks(1, 0.02));
  EXPECT_EQ(terrain.kind(), TerrainKind::kRandomBlocks);
  EXPECT_EQ(terrain.random_blocks().seed, 1u);
  try {
    terrain.slope();
    FAIL() << "no exception";
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("asked for the slope parameters of a random_blocks terrain"));
  }
  EXPECT_STREQ(TerrainKindName(TerrainKind::kWaveField), "wave_field");
  EXPECT_GT(terrain.SuggestedSampleSpacing(), 0);
  EXPECT_LE(terrain.SuggestedSampleSpacing(), 0.05);
}

TEST(TerrainTest, FactoriesRejectOutOfRangeParameters) {
  SlopeTerrain steep;
  steep.angle_deg = 30;
  try {
    Terrain::Slope(steep);
    FAIL() << "no exception";
  } catch (const TerrainError& e) {
    EXPECT_STREQ(e.what(),
                 "Terrain::Slope: angle_deg: expected a value in [-25, 25] deg, found 30");
  }
  WaveFieldTerrain wave;
  wave.amplitude_x = 0.4;
  wave.wavelength_x = 1.0;
  EXPECT_THROW(Terrain::WaveField(wave), TerrainError);
  wave.amplitude_x = 0.05;
  wave.wavelength_y = 0;
  EXPECT_THROW(Terrain::WaveField(wave), TerrainError);
  RandomBlocksTerrain blocks = Blocks(1, 0.5);  // ramp longer than a block
  try {
    Terrain::RandomBlocks(blocks);
    FAIL() << "no exception";
  } catch (const TerrainError& e) {
    EXPECT_THAT(e.what(), HasSubstr("Terrain::RandomBlocks: ramp_length"));
  }
  EXPECT_THROW(Terrain::Flat(std::numeric_limits<double>::quiet_NaN()), TerrainError);
}

}  // namespace
}  // namespace marlo::plants
