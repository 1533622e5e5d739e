#pragma once
// Internal to marlo_render (not installed): a TriangleMesh uploaded to the GPU (one vertex
// array, interleaved position and normal at attribute locations 0 and 1).
// Needs a current context for its whole life.

#include "render/triangle_mesh.h"

namespace marlo::render {

class GlMesh {
 public:
  explicit GlMesh(const TriangleMesh& mesh);
  ~GlMesh();
  GlMesh(const GlMesh&) = delete;
  GlMesh& operator=(const GlMesh&) = delete;

  void Draw() const;
  std::size_t triangle_count() const { return index_count_ / 3; }

 private:
  unsigned vertex_array_ = 0, vertex_buffer_ = 0, index_buffer_ = 0;
  std::size_t index_count_ = 0;
};

}  // namespace marlo::render
