#pragma once
// Reads STL meshes (binary or ASCII), the mesh format URDF <mesh> elements
// most often name. STL stores one normal per facet, so the returned mesh has
// three vertices of its own per triangle and shades facets flat.

#include <Eigen/Core>
#include <filesystem>

#include "render/triangle_mesh.h"

namespace marlo::render {

// Loads `path` and multiplies every vertex by `scale` (URDF <mesh scale>).
// Binary or ASCII is decided from the content, not the name: a binary file's
// size is exactly 84 + 50 * (its triangle count). Throws std::runtime_error
// naming the file and what is wrong (missing, truncated, a malformed number
// at line N, no facets).
TriangleMesh LoadStlMesh(const std::filesystem::path& path,
                         const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace marlo::render
