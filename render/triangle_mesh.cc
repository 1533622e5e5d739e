#include "render/triangle_mesh.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace marlo::render {
namespace {

void RequirePositive(const char* what, double value) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(what) + " must be a positive finite number, got " +
                                std::to_string(value));
  }
}

std::uint32_t AddVertex(TriangleMesh& mesh, const Eigen::Vector3f& position,
                        const Eigen::Vector3f& normal) {
  mesh.positions.push_back(position);
  mesh.normals.push_back(normal);
  return static_cast<std::uint32_t>(mesh.positions.size() - 1);
}

}  // namespace

void TriangleMesh::Append(const TriangleMesh& other) {
  const auto offset = static_cast<std::uint32_t>(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  for (std::uint32_t index : other.indices) indices.push_back(index + offset);
}

TriangleMesh MakeBoxMesh(const Eigen::Vector3d& size) {
  RequirePositive("box size x", size.x());
  RequirePositive("box size y", size.y());
  RequirePositive("box size z", size.z());
  const Eigen::Vector3f half = (0.5 * size).cast<float>();
  TriangleMesh mesh;
  // Each face: its outward axis, and two in-plane axes u, v with u x v = normal.
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {1.0f, -1.0f}) {
      Eigen::Vector3f normal = Eigen::Vector3f::Zero();
      normal[axis] = sign;
      Eigen::Vector3f u = Eigen::Vector3f::Zero();
      u[(axis + 1) % 3] = 1;
      const Eigen::Vector3f v = normal.cross(u);
      const Eigen::Vector3f centre = normal.cwiseProduct(half);
      const Eigen::Vector3f du = u.cwiseProduct(half);
      const Eigen::Vector3f dv = v.cwiseProduct(half);
      const std::uint32_t a = AddVertex(mesh, centre - du - dv, normal);
      const std::uint32_t b = AddVertex(mesh, centre + du - dv, normal);
      const std::uint32_t c = AddVertex(mesh, centre + du + dv, normal);
      const std::uint32_t d = AddVertex(mesh, centre - du + dv, normal);
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
  }
  return mesh;
}

TriangleMesh MakeCylinderMesh(double radius, double length, int segments) {
  RequirePositive("cylinder radius", radius);
  RequirePositive("cylinder length", length);
  if (segments < 3) throw std::invalid_argument("cylinder needs at least 3 segments");
  TriangleMesh mesh;
  const float r = static_cast<float>(radius);
  const float half = static_cast<float>(0.5 * length);
  const double step = 2 * std::numbers::pi / segments;
  // Side: a ring of vertices at each end with radial normals.
  for (int i = 0; i <= segments; ++i) {
    const float c = static_cast<float>(std::cos(i * step));
    const float s = static_cast<float>(std::sin(i * step));
    const Eigen::Vector3f normal(c, s, 0);
    AddVertex(mesh, {r * c, r * s, -half}, normal);
    AddVertex(mesh, {r * c, r * s, half}, normal);
  }
  for (int i = 0; i < segments; ++i) {
    const auto bottom = static_cast<std::uint32_t>(2 * i);
    mesh.indices.insert(mesh.indices.end(),
                        {bottom, bottom + 2, bottom + 3, bottom, bottom + 3, bottom + 1});
  }
  // Caps: a fan around a centre vertex each.
  for (float sign : {1.0f, -1.0f}) {
    const Eigen::Vector3f normal(0, 0, sign);
    const std::uint32_t centre = AddVertex(mesh, {0, 0, sign * half}, normal);
    for (int i = 0; i < segments; ++i) {
      AddVertex(mesh,
                {r * static_cast<float>(std::cos(i * step)),
                 r * static_cast<float>(std::sin(i * step)), sign * half},
                normal);
    }
    for (int i = 0; i < segments; ++i) {
      const std::uint32_t a = centre + 1 + i;
      const std::uint32_t b = centre + 1 + (i + 1) % segments;
      if (sign > 0) {
        mesh.indices.insert(mesh.indices.end(), {centre, a, b});
      } else {
        mesh.indices.insert(mesh.indices.end(), {centre, b, a});
      }
    }
  }
  return mesh;
}

TriangleMesh MakeSphereMesh(double radius, int stacks, int slices) {
  RequirePositive("sphere radius", radius);
  if (stacks < 2 || slices < 3)
    throw std::invalid_argument("sphere needs >= 2 stacks, >= 3 slices");
  TriangleMesh mesh;
  for (int i = 0; i <= stacks; ++i) {
    const double polar = std::numbers::pi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double azimuth = 2 * std::numbers::pi * j / slices;
      const Eigen::Vector3f normal(static_cast<float>(std::sin(polar) * std::cos(azimuth)),
                                   static_cast<float>(std::sin(polar) * std::sin(azimuth)),
                                   static_cast<float>(std::cos(polar)));
      AddVertex(mesh, static_cast<float>(radius) * normal, normal);
    }
  }
  const auto row = static_cast<std::uint32_t>(slices + 1);
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const auto a = static_cast<std::uint32_t>(i * row + j);
      const std::uint32_t b = a + row;
      // Skip the degenerate triangles at the poles.
      if (i != 0) mesh.indices.insert(mesh.indices.end(), {a, b, a + 1});
      if (i != stacks - 1) mesh.indices.insert(mesh.indices.end(), {a + 1, b, b + 1});
    }
  }
  return mesh;
}

}  // namespace marlo::render
