#pragma once
// Renders the robot and the terrain into an RGB image with no display: an
// OpenGL 3.3 core context on Mesa's software rasterizer (OSMesa, llvmpipe).
//
//   RobotDescription + terrain height --> [ OffscreenRenderer ] --Render(SceneFrame)--> Image
//
// Each link is drawn with its URDF visual shapes (box, cylinder, sphere, STL
// mesh) in its URDF colour, Blinn-Phong lit by one directional light whose
// shadow map puts the robot's shadow on the terrain. The terrain is any height
// function, meshed around the camera target, with grid lines in the shader.
// A plain class (no framework types) so a diagram block can wrap it.

#include <memory>
#include <string>
#include <vector>

#include "plants/model/robot_description.h"
#include "render/camera.h"
#include "render/height_field_mesh.h"
#include "render/image.h"
#include "render/render_options.h"
#include "render/scene_frame.h"

namespace marlo::render {

class OffscreenRenderer {
 public:
  // The side of the cube drawn for a missing mesh, m.
  static constexpr double kPlaceholderSize = 0.05;

  // An empty terrain height draws no ground. Throws std::invalid_argument
  // for bad options or a visual shape with a bad size (naming link and
  // shape), std::runtime_error if a mesh file cannot be read (naming the
  // link and file) or the OpenGL context cannot be created. A mesh the
  // loader did not find (VisualShape::mesh_missing) is drawn as a
  // placeholder, a kPlaceholderSize cube, and listed in warnings().
  OffscreenRenderer(const plants::RobotDescription& robot, TerrainSurface terrain,
                    RenderOptions options = {});
  OffscreenRenderer(const plants::RobotDescription& robot, HeightFunction terrain,
                    RenderOptions options = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Draws one frame. Throws std::invalid_argument if a link pose or the
  // torso pose is not finite, or a pose names a link the robot lacks
  // (naming the link).
  Image Render(const SceneFrame& frame);

  // The camera Render uses for `frame` (for projecting points in tests).
  Camera CameraFor(const SceneFrame& frame) const;
  const RenderOptions& options() const;
  // One message per visual drawn as a placeholder (naming link and file).
  const std::vector<std::string>& warnings() const;
  // GL_RENDERER and GL_VERSION of the context, e.g. "llvmpipe (LLVM 15.0.6,
  // 256 bits), 4.5 (Core Profile) Mesa 22.3.6", for reports.
  std::string gl_description() const;
  // Size of the current terrain mesh and how often it was rebuilt, for
  // benchmarks (rendering cost on llvmpipe grows with the triangle count).
  std::size_t terrain_triangle_count() const;
  int terrain_rebuild_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace marlo::render
