#pragma once
// Everything about a rendered picture that is not the scene itself.

#include <Eigen/Core>

#include "render/camera.h"
#include "render/image.h"

namespace marlo::render {

struct RenderOptions {
  int width = 640;  // pixels; any positive size renders (videos need even sizes)
  int height = 480;
  CameraOptions camera;
  bool overlay = true;                 // time and speeds in the top-left corner
  bool shadows = true;                 // the robot's shadow on the terrain (a shadow map)
  int shadow_map_size = 512;           // texels per side: 1.2 cm at the default extent
  double shadow_extent = 3.0;          // m, half-width of the shadowed square around the target
  bool terrain_casts_shadows = false;  // blocks shading each other; costs a second terrain pass
  int msaa_samples = 0;                // 0 = no anti-aliasing, else 2 or 4 (llvmpipe's limit)
  // The direction sunlight travels in the world (need not be unit): from
  // behind the side camera's left shoulder, so the side view is lit and the
  // shadow falls beside the robot, not hidden under it.
  Eigen::Vector3d light_direction{0.35, 0.45, -1.0};
  // The terrain is meshed in a square window around the camera target: at
  // the sampling spacings within terrain_detail_radius of the target, ever
  // coarser beyond (software rasterizers pay per triangle). It is re-meshed
  // when the target has moved a quarter of the detail radius; fog hides its edge.
  double terrain_half_extent = 9.0;    // m
  double terrain_detail_radius = 4.0;  // m
  double terrain_spacing = 0.05;       // m between height samples along x
  double terrain_spacing_y = 0;  // m along y; 0 = terrain_spacing (TerrainSampling picks both)
  double grid_spacing = 0.5;     // m between grid lines; every second line is darker
  Eigen::Vector3d terrain_colour{0.62, 0.66, 0.58};
  Eigen::Vector3d sky_colour{0.78, 0.85, 0.92};

  // Throws std::invalid_argument naming the field, its value and what was expected.
  void Validate() const;
};

}  // namespace marlo::render
