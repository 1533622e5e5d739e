#include "render/stl_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "tests/render/test_files.h"

namespace marlo::render {
namespace {

using ::testing::HasSubstr;

std::string BinaryStl(const std::vector<std::array<float, 12>>& facets) {
  std::string bytes(80, ' ');
  const auto count = static_cast<std::uint32_t>(facets.size());
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& facet : facets) {
    bytes.append(reinterpret_cast<const char*>(facet.data()), 48);
    bytes.append(2, '\0');
  }
  return bytes;
}

TEST(StlReaderTest, ReadsBinaryFacetsAndAppliesTheScale) {
  const auto folder = testing::FreshTestFolder();
  // Header text starting with "solid" must not fool the format detection.
  std::string bytes =
      BinaryStl({{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1}});
  bytes.replace(0, 5, "solid");
  testing::WriteText(folder / "part.stl", bytes);
  const TriangleMesh mesh = LoadStlMesh(folder / "part.stl", {2, 3, 4});
  ASSERT_EQ(mesh.triangle_count(), 2u);
  EXPECT_TRUE(mesh.positions[1].isApprox(Eigen::Vector3f(2, 0, 0)));
  EXPECT_TRUE(mesh.positions[2].isApprox(Eigen::Vector3f(0, 3, 0)));
  EXPECT_TRUE(mesh.normals[0].isApprox(Eigen::Vector3f(0, 0, 1)));
  // The second facet's stored normal is zero: it is recomputed (+x).
  EXPECT_TRUE(mesh.normals[3].isApprox(Eigen::Vector3f(1, 0, 0)));
}

TEST(StlReaderTest, ReadsAsciiFacets) {
  const auto folder = testing::FreshTestFolder();
  testing::WriteText(folder / "tri.stl",
                     "solid tri\n"
                     "  facet normal 0 0 1\n    outer loop\n"
                     "      vertex 0 0 0\n      vertex 1 0 0\n      vertex 0 1 0\n"
                     "    endloop\n  endfacet\n"
                     "endsolid tri\n");
  const TriangleMesh mesh = LoadStlMesh(folder / "tri.stl");
  ASSERT_EQ(mesh.triangle_count(), 1u);
  EXPECT_TRUE(mesh.positions[2].isApprox(Eigen::Vector3f(0, 1, 0)));
}

TEST(StlReaderTest, ReportsMissingTruncatedAndMalformedFiles) {
  const auto folder = testing::FreshTestFolder();
  EXPECT_THAT([&] { LoadStlMesh(folder / "absent.stl"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("absent.stl: cannot open")));
  std::string truncated = BinaryStl({{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0}});
  truncated.resize(truncated.size() - 10);
  testing::WriteText(folder / "truncated.stl", truncated);
  EXPECT_THAT([&] { LoadStlMesh(folder / "truncated.stl"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("neither ASCII")));
  testing::WriteText(folder / "bad.stl",
                     "solid bad\n facet normal 0 0 1\n  outer loop\n   vertex 0 zero 0\n");
  EXPECT_THAT([&] { LoadStlMesh(folder / "bad.stl"); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("bad.stl: line 4: expected three numbers after 'vertex'")));
  testing::WriteText(folder / "empty.stl", "solid nothing\nendsolid nothing\n");
  EXPECT_THAT([&] { LoadStlMesh(folder / "empty.stl"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("contains no facets")));
}

}  // namespace
}  // namespace marlo::render
