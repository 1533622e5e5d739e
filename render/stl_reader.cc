#include "render/stl_reader.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace marlo::render {
namespace {

[[noreturn]] void Fail(const std::filesystem::path& path, const std::string& what) {
  throw std::runtime_error("STL file " + path.string() + ": " + what);
}

// Appends one facet; the facet normal is recomputed from the vertices (the
// stored one is often zero or stale) and, when degenerate, taken from the file.
void AddFacet(TriangleMesh& mesh, const Eigen::Vector3f& stored_normal,
              const Eigen::Vector3f (&vertices)[3], const Eigen::Vector3f& scale) {
  Eigen::Vector3f p[3];
  for (int i = 0; i < 3; ++i) p[i] = vertices[i].cwiseProduct(scale);
  Eigen::Vector3f normal = (p[1] - p[0]).cross(p[2] - p[0]);
  if (normal.norm() > 1e-12f) {
    normal.normalize();
  } else if (stored_normal.norm() > 1e-6f) {
    normal = stored_normal.normalized();
  } else {
    normal = Eigen::Vector3f::UnitZ();
  }
  const auto first = static_cast<std::uint32_t>(mesh.positions.size());
  for (int i = 0; i < 3; ++i) {
    mesh.positions.push_back(p[i]);
    mesh.normals.push_back(normal);
    mesh.indices.push_back(first + i);
  }
}

TriangleMesh ParseBinary(const std::filesystem::path& path, const std::string& bytes,
                         const Eigen::Vector3f& scale) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);  // little-endian, as is every supported host
  TriangleMesh mesh;
  const char* record = bytes.data() + 84;
  for (std::uint32_t t = 0; t < count; ++t, record += 50) {
    float values[12];
    std::memcpy(values, record, sizeof values);
    for (float value : values) {
      if (!std::isfinite(value))
        Fail(path, "facet " + std::to_string(t) + " has a non-finite value");
    }
    const Eigen::Vector3f vertices[3] = {{values[3], values[4], values[5]},
                                         {values[6], values[7], values[8]},
                                         {values[9], values[10], values[11]}};
    AddFacet(mesh, {values[0], values[1], values[2]}, vertices, scale);
  }
  return mesh;
}

TriangleMesh ParseAscii(const std::filesystem::path& path, const std::string& text,
                        const Eigen::Vector3f& scale) {
  TriangleMesh mesh;
  std::istringstream lines(text);
  std::string line;
  int line_number = 0;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  Eigen::Vector3f vertices[3];
  int vertex_count = 0;
  auto read_vector = [&](std::istringstream& in, const char* what) {
    Eigen::Vector3f v;
    if (!(in >> v.x() >> v.y() >> v.z()) || !v.allFinite()) {
      Fail(path,
           "line " + std::to_string(line_number) + ": expected three numbers after '" + what + "'");
    }
    return v;
  };
  while (std::getline(lines, line)) {
    ++line_number;
    std::istringstream in(line);
    std::string keyword;
    if (!(in >> keyword)) continue;
    if (keyword == "facet") {
      std::string normal_word;
      in >> normal_word;
      normal = read_vector(in, "facet normal");
      vertex_count = 0;
    } else if (keyword == "vertex") {
      if (vertex_count == 3) {
        Fail(path, "line " + std::to_string(line_number) + ": more than 3 vertices in a facet");
      }
      vertices[vertex_count++] = read_vector(in, "vertex");
    } else if (keyword == "endfacet") {
      if (vertex_count != 3) {
        Fail(path, "line " + std::to_string(line_number) + ": facet has " +
                       std::to_string(vertex_count) + " vertices, expected 3");
      }
      AddFacet(mesh, normal, vertices, scale);
    }
  }
  return mesh;
}

}  // namespace

TriangleMesh LoadStlMesh(const std::filesystem::path& path, const Eigen::Vector3d& scale) {
  std::ifstream file(path, std::ios::binary);
  if (!file) Fail(path, "cannot open (does it exist?)");
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (!scale.allFinite() || scale.cwiseAbs().minCoeff() <= 0) {
    Fail(path, "mesh scale must be finite and non-zero");
  }
  const Eigen::Vector3f scale_f = scale.cast<float>();
  TriangleMesh mesh;
  bool binary = false;
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    binary = bytes.size() == 84 + 50 * static_cast<std::uint64_t>(count);
  }
  if (binary) {
    mesh = ParseBinary(path, bytes, scale_f);
  } else if (bytes.compare(0, 5, "solid") == 0) {
    mesh = ParseAscii(path, bytes, scale_f);
  } else {
    Fail(path, "neither ASCII (starting with 'solid') nor binary (size " +
                   std::to_string(bytes.size()) + " bytes is not 84 + 50 x triangle count)");
  }
  if (mesh.indices.empty()) Fail(path, "contains no facets");
  return mesh;
}

}  // namespace marlo::render
