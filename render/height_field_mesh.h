#pragma once
// Turns any terrain height function into a lit triangle mesh by sampling it
// on a regular grid: flat ground, slopes, wave fields and random blocks all go
// through the same path. Block edges become ramps one grid spacing wide, so
// the spacing should be small against the blocks (a few cm).

#include <functional>
#include <utility>
#include <vector>

#include "render/triangle_mesh.h"

namespace marlo::render {

using HeightFunction = std::function<double(double x, double y)>;

// A height function plus where it is steep: x intervals [begin, end] over
// which the height changes abruptly along x (random block edges; vertical when
// begin == end). Those are meshed sharp: samples at both ends, flat-shaded
// faces between, and no normal smoothing across them, so coarse sampling can
// be used everywhere else.
struct TerrainSurface {
  HeightFunction height;  // empty: no terrain
  std::vector<std::pair<double, double>> steep_x_intervals;
};

struct GridRegion {
  double x_min = -5, x_max = 5;
  double y_min = -5, y_max = 5;
  double spacing = 0.04;  // m between samples along x
  double spacing_y = 0;   // m between samples along y; 0 = same as along x
  double y_spacing() const { return spacing_y > 0 ? spacing_y : spacing; }
};

// Samples `height` at every grid point of `region` (the grid includes both
// ends) and triangulates; normals come from central differences of the
// samples. Throws std::invalid_argument for an empty region, a non-positive
// spacing, more than 4 million samples, or a height that is not finite
// (naming the point).
TriangleMesh MakeHeightFieldMesh(const HeightFunction& height, const GridRegion& region);

// The same on a tensor grid: samples at every (xs[i], ys[j]). Both lists must
// be strictly increasing with at least two entries.
TriangleMesh MakeHeightFieldMesh(const HeightFunction& height, const std::vector<double>& xs,
                                 const std::vector<double>& ys);

// A mesh of `surface` over the tensor grid `xs` x `ys`, with the steep
// intervals inside [xs.front(), xs.back()] inserted as sharp features.
TriangleMesh MakeTerrainMesh(const TerrainSurface& surface, const std::vector<double>& xs,
                             const std::vector<double>& ys);

// Sample coordinates along one axis for a mesh that is fine near the camera
// target and coarse far away (where fog and perspective hide detail): every
// `fine` metres within `fine_radius` of `centre`, then spacings growing by
// `growth` per sample up to `coarse`, out to `half_extent` either side.
// Software rasterizers pay per triangle, so this keeps detailed terrain cheap.
std::vector<double> GradedSamples(double centre, double half_extent, double fine,
                                  double fine_radius, double coarse, double growth = 1.25);

}  // namespace marlo::render
