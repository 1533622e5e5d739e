#include "render/terrain_surface.h"

#include <algorithm>
#include <cmath>

namespace marlo::render {
namespace {

// Finer than 1 cm costs vertices without visible gain; coarser than 0.5 m
// makes the grid-line shading of slopes and waves facet visibly.
constexpr double kFinest = 0.01;
constexpr double kCoarsest = 0.5;

double Clamp(double spacing) { return std::clamp(spacing, kFinest, kCoarsest); }

}  // namespace

TerrainSampling SamplingFor(const plants::Terrain& terrain) {
  switch (terrain.kind()) {
    case plants::TerrainKind::kFlat:
      return {kCoarsest, kCoarsest};
    case plants::TerrainKind::kSlope:
      return {0.25, 0.25};
    case plants::TerrainKind::kWaveField: {
      const plants::WaveFieldTerrain& w = terrain.wave_field();
      double x = 0.25, y = 0.25;
      if (w.amplitude_x > 0) x = std::min(x, w.wavelength_x / 16);
      if (w.ramp_length > 0) x = std::min(x, w.ramp_length / 4);
      if (w.amplitude_y > 0) y = std::min(y, w.wavelength_y / 16);
      return {Clamp(x), Clamp(y)};
    }
    case plants::TerrainKind::kRandomBlocks:
      // Treads are flat and SurfaceOf hands over the edges: no fine grid needed.
      return {0.25, kCoarsest};
  }
  return {0.05, 0.05};
}

HeightFunction HeightFunctionOf(plants::Terrain terrain) {
  return [terrain = std::move(terrain)](double x, double y) { return terrain.Height(x, y); };
}

TerrainSurface SurfaceOf(const plants::Terrain& terrain) {
  TerrainSurface surface{HeightFunctionOf(terrain), {}};
  for (const plants::StepEdge& edge : terrain.StepEdges()) {
    surface.steep_x_intervals.emplace_back(edge.x - 0.5 * edge.ramp_length,
                                           edge.x + 0.5 * edge.ramp_length);
  }
  return surface;
}

void UseTerrainSampling(const plants::Terrain& terrain, RenderOptions* options) {
  const TerrainSampling sampling = SamplingFor(terrain);
  options->terrain_spacing = sampling.spacing_x;
  options->terrain_spacing_y = sampling.spacing_y;
}

}  // namespace marlo::render
