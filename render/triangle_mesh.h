#pragma once
// Indexed triangle meshes in a shape's own frame, with one normal per vertex,
// and generators for the URDF's primitive shapes. Vertices on sharp edges are
// duplicated so flat faces shade flat.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace marlo::render {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  // unit, one per position
  std::vector<std::uint32_t> indices;    // three per triangle, counter-clockwise seen from outside

  std::size_t triangle_count() const { return indices.size() / 3; }
  void Append(const TriangleMesh& other);
};

// A box centred on the origin with full side lengths `size` (URDF <box size>).
TriangleMesh MakeBoxMesh(const Eigen::Vector3d& size);
// A cylinder centred on the origin, axis along z (URDF <cylinder>).
TriangleMesh MakeCylinderMesh(double radius, double length, int segments = 24);
// A sphere centred on the origin (UV sphere).
TriangleMesh MakeSphereMesh(double radius, int stacks = 12, int slices = 24);

}  // namespace marlo::render
