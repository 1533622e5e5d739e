#pragma once
// Adapts a plants::Terrain to the renderer: its height function, and grid
// spacings that resolve its features without meshing flat ground finely.
// Random blocks are flat between their edges, which are meshed as sharp
// features, so they need only coarse sampling.

#include "plants/terrain/terrain.h"
#include "render/height_field_mesh.h"
#include "render/render_options.h"

namespace marlo::render {

struct TerrainSampling {
  double spacing_x = 0.05;  // m
  double spacing_y = 0.05;  // m
};

TerrainSampling SamplingFor(const plants::Terrain& terrain);

// A height function holding its own copy of `terrain`.
HeightFunction HeightFunctionOf(plants::Terrain terrain);
// The height function plus the random blocks' edges as steep intervals.
TerrainSurface SurfaceOf(const plants::Terrain& terrain);

// Sets options->terrain_spacing and terrain_spacing_y from SamplingFor.
void UseTerrainSampling(const plants::Terrain& terrain, RenderOptions* options);

}  // namespace marlo::render
