#include "render/render_options.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace marlo::render {
namespace {

template <typename T>
void Require(bool ok, const char* field, const T& value, const char* expected) {
  if (ok) return;
  std::ostringstream message;
  message << "render option " << field << " is " << value << ", expected " << expected;
  throw std::invalid_argument(message.str());
}

}  // namespace

void RenderOptions::Validate() const {
  Require(width > 0 && width <= 8192, "width", width, "1 to 8192 pixels");
  Require(height > 0 && height <= 8192, "height", height, "1 to 8192 pixels");
  camera.Validate();
  Require(shadow_map_size >= 64 && shadow_map_size <= 8192, "shadow_map_size", shadow_map_size,
          "64 to 8192");
  Require(std::isfinite(shadow_extent) && shadow_extent > 0, "shadow_extent", shadow_extent,
          "a positive number of metres");
  Require(msaa_samples == 0 || msaa_samples == 1 || msaa_samples == 2 || msaa_samples == 4,
          "msaa_samples", msaa_samples, "0, 1, 2 or 4");
  Require(light_direction.allFinite() && light_direction.norm() > 1e-9, "light_direction",
          light_direction.transpose(), "a finite non-zero vector");
  Require(std::isfinite(terrain_half_extent) && terrain_half_extent > 0, "terrain_half_extent",
          terrain_half_extent, "a positive number of metres");
  Require(std::isfinite(terrain_detail_radius) && terrain_detail_radius > 0,
          "terrain_detail_radius", terrain_detail_radius, "a positive number of metres");
  Require(std::isfinite(terrain_spacing) && terrain_spacing >= 0.005 &&
              terrain_spacing <= terrain_half_extent,
          "terrain_spacing", terrain_spacing, "between 0.005 m and terrain_half_extent");
  Require(std::isfinite(terrain_spacing_y) && terrain_spacing_y >= 0 &&
              terrain_spacing_y <= terrain_half_extent,
          "terrain_spacing_y", terrain_spacing_y, "0 (same as x) up to terrain_half_extent");
  Require(std::isfinite(grid_spacing) && grid_spacing > 0, "grid_spacing", grid_spacing,
          "a positive number of metres");
  Require(terrain_colour.allFinite() && terrain_colour.minCoeff() >= 0 &&
              terrain_colour.maxCoeff() <= 1,
          "terrain_colour", terrain_colour.transpose(), "components in [0, 1]");
  Require(sky_colour.allFinite() && sky_colour.minCoeff() >= 0 && sky_colour.maxCoeff() <= 1,
          "sky_colour", sky_colour.transpose(), "components in [0, 1]");
}

}  // namespace marlo::render
