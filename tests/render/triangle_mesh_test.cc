#include "render/triangle_mesh.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace marlo::render {
namespace {

using ::testing::HasSubstr;

// Every triangle of a convex shape centred on the origin winds
// counter-clockwise seen from outside and has outward vertex normals.
void ExpectOutwardFacing(const TriangleMesh& mesh) {
  ASSERT_EQ(mesh.positions.size(), mesh.normals.size());
  ASSERT_EQ(mesh.indices.size() % 3, 0u);
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Eigen::Vector3f a = mesh.positions[mesh.indices[t]];
    const Eigen::Vector3f b = mesh.positions[mesh.indices[t + 1]];
    const Eigen::Vector3f c = mesh.positions[mesh.indices[t + 2]];
    const Eigen::Vector3f centroid = (a + b + c) / 3;
    EXPECT_GT((b - a).cross(c - a).dot(centroid), 0) << "triangle " << t / 3;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f n = mesh.normals[mesh.indices[t + k]];
      EXPECT_NEAR(n.norm(), 1, 1e-5);
      EXPECT_GE(n.dot(mesh.positions[mesh.indices[t + k]]), -1e-6);
    }
  }
}

TEST(TriangleMeshTest, BoxHasTwelveTrianglesSpanningItsSize) {
  const TriangleMesh box = MakeBoxMesh({0.2, 0.4, 1.0});
  EXPECT_EQ(box.triangle_count(), 12u);
  Eigen::Vector3f low = box.positions[0], high = box.positions[0];
  for (const auto& p : box.positions) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  EXPECT_TRUE(low.isApprox(Eigen::Vector3f(-0.1f, -0.2f, -0.5f)));
  EXPECT_TRUE(high.isApprox(Eigen::Vector3f(0.1f, 0.2f, 0.5f)));
  ExpectOutwardFacing(box);
}

TEST(TriangleMeshTest, CylinderAndSphereVerticesLieOnTheirSurfaces) {
  const TriangleMesh cylinder = MakeCylinderMesh(0.05, 0.4, 16);
  for (const auto& p : cylinder.positions) {
    EXPECT_LE(p.head<2>().norm(), 0.05f + 1e-6f);
    EXPECT_LE(std::abs(p.z()), 0.2f + 1e-6f);
  }
  ExpectOutwardFacing(cylinder);
  const TriangleMesh sphere = MakeSphereMesh(0.3, 8, 16);
  for (const auto& p : sphere.positions) EXPECT_NEAR(p.norm(), 0.3, 1e-6);
  ExpectOutwardFacing(sphere);
}

TEST(TriangleMeshTest, AppendOffsetsIndices) {
  TriangleMesh mesh = MakeBoxMesh({1, 1, 1});
  const std::size_t vertices = mesh.positions.size();
  mesh.Append(MakeBoxMesh({1, 1, 1}));
  EXPECT_EQ(mesh.triangle_count(), 24u);
  EXPECT_EQ(mesh.indices[36], mesh.indices[0] + vertices);
}

TEST(TriangleMeshTest, RejectsNonPositiveSizes) {
  EXPECT_THAT(
      [] {
        MakeBoxMesh({1, 0, 1});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("box size y")));
  EXPECT_THAT([] { MakeCylinderMesh(-1, 1); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("cylinder radius")));
  EXPECT_THAT([] { MakeSphereMesh(std::nan("")); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("sphere radius")));
}

}  // namespace
}  // namespace marlo::render
