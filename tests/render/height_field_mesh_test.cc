#include "render/height_field_mesh.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace marlo::render {
namespace {

using ::testing::HasSubstr;

TEST(HeightFieldMeshTest, SamplesTheHeightOnAGridWithSlopeNormals) {
  const double slope = 0.1;
  const TriangleMesh mesh =
      MakeHeightFieldMesh([&](double x, double) { return slope * x; }, {-1, 1, -0.5, 0.5, 0.25});
  EXPECT_EQ(mesh.positions.size(), 9u * 5u);
  EXPECT_EQ(mesh.triangle_count(), 8u * 4u * 2u);
  const Eigen::Vector3f expected_normal =
      Eigen::Vector3f(static_cast<float>(-slope), 0, 1).normalized();
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    EXPECT_NEAR(mesh.positions[i].z(), slope * mesh.positions[i].x(), 1e-6);
    EXPECT_TRUE(mesh.normals[i].isApprox(expected_normal, 1e-5f));
  }
  // Triangles face up (counter-clockwise seen from above).
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const auto& a = mesh.positions[mesh.indices[t]];
    const auto& b = mesh.positions[mesh.indices[t + 1]];
    const auto& c = mesh.positions[mesh.indices[t + 2]];
    EXPECT_GT((b - a).cross(c - a).z(), 0);
  }
}

TEST(HeightFieldMeshTest, NamesTheSampleWhereTheHeightIsNotFinite) {
  EXPECT_THAT(
      [] {
        MakeHeightFieldMesh([](double x, double) { return x > 0.4 ? std::nan("") : 0.0; },
                            {0, 1, 0, 1, 0.5});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          HasSubstr("terrain height at (0.5, 0) is nan, expected a finite number")));
  EXPECT_THAT(
      [] {
        MakeHeightFieldMesh([](double, double) { return 0.0; }, {0, 1, 0, 1, 0});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("spacing > 0")));
}

}  // namespace
}  // namespace marlo::render

namespace marlo::render {
namespace {

TEST(HeightFieldMeshTest, GradedSamplesAreFineNearTheCentreAndCoarseFarAway) {
  const std::vector<double> xs = GradedSamples(10, 9, 0.02, 4, 0.5);
  ASSERT_GE(xs.size(), 2u);
  EXPECT_NEAR(xs.front(), 1, 0.5);
  EXPECT_GE(xs.back(), 19 - 1e-9);
  for (std::size_t i = 1; i < xs.size(); ++i) {
    const double step = xs[i] - xs[i - 1];
    EXPECT_GT(step, 0);
    const double distance = std::min(std::abs(xs[i] - 10), std::abs(xs[i - 1] - 10));
    if (distance < 4 - 1e-9) {
      EXPECT_NEAR(step, 0.02, 1e-9) << "at " << xs[i];
    }
    EXPECT_LE(step, 0.5 + 1e-12);
  }
  // Far fewer samples than a uniform 2 cm grid over 18 m (901).
  EXPECT_LT(xs.size(), 460u);
  EXPECT_THROW(GradedSamples(0, 1, 0, 1, 1), std::invalid_argument);
}

TEST(HeightFieldMeshTest, SteepIntervalsBecomeSharpRisersWithFlatTreads) {
  // A 0.1 m vertical step at x = 0.5 between flat treads.
  TerrainSurface surface{[](double x, double) { return x < 0.5 ? 0.0 : 0.1; }, {{0.5, 0.5}}};
  const TriangleMesh mesh = MakeTerrainMesh(surface, {0, 0.25, 0.5, 0.75, 1.0}, {0, 1});
  int riser_triangles = 0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Eigen::Vector3f& a = mesh.positions[mesh.indices[t]];
    const Eigen::Vector3f& b = mesh.positions[mesh.indices[t + 1]];
    const Eigen::Vector3f& c = mesh.positions[mesh.indices[t + 2]];
    const float height_span = std::max({a.z(), b.z(), c.z()}) - std::min({a.z(), b.z(), c.z()});
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& n = mesh.normals[mesh.indices[t + k]];
      if (height_span > 0.05f) {
        // The riser faces back down the step (-x), nearly horizontal.
        EXPECT_LT(n.x(), -0.99f);
      } else {
        // Treads keep straight-up normals right to the edge: nothing is
        // smoothed across the step.
        EXPECT_NEAR(n.z(), 1.0f, 1e-6f);
      }
    }
    if (height_span > 0.05f) {
      ++riser_triangles;
      EXPECT_LT(std::max({a.x(), b.x(), c.x()}) - std::min({a.x(), b.x(), c.x()}), 0.002f);
    }
  }
  EXPECT_EQ(riser_triangles, 2);
  // The regular sample at the step itself is replaced by the riser's two.
  for (const auto& p : mesh.positions) {
    if (std::abs(p.x() - 0.5f) < 1e-6f) {
      ADD_FAILURE() << "a vertex sits on the step edge";
    }
  }
}

TEST(HeightFieldMeshTest, RampsGetSeveralFlatShadedCells) {
  TerrainSurface surface{[](double x, double) { return std::clamp(x - 0.4, 0.0, 0.2); },
                         {{0.4, 0.6}}};
  const TriangleMesh mesh = MakeTerrainMesh(surface, {0, 0.5, 1.0}, {0, 1});
  int ramp_vertices = 0;
  for (std::uint32_t i : mesh.indices) {
    if (mesh.positions[i].x() > 0.401f && mesh.positions[i].x() < 0.599f) {
      ++ramp_vertices;
      EXPECT_TRUE(mesh.normals[i].isApprox(Eigen::Vector3f(-1, 0, 1).normalized(), 1e-5f));
    }
  }
  EXPECT_GT(ramp_vertices, 0);
  EXPECT_THAT(
      [] {
        MakeTerrainMesh({[](double, double) { return 0.0; }, {{1.0, 0.5}}}, {0, 2}, {0, 1});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::HasSubstr("steep interval [1, 0.5]")));
}

}  // namespace
}  // namespace marlo::render
