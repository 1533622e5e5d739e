#include "render/height_field_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace marlo::render {
namespace {

constexpr long long kMaxSamples = 4'000'000;

void RequireIncreasing(const std::vector<double>& samples, const char* axis) {
  if (samples.size() < 2) {
    throw std::invalid_argument(std::string("MakeHeightFieldMesh: need at least two ") + axis +
                                " samples, got " + std::to_string(samples.size()));
  }
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (!(samples[i] > samples[i - 1])) {
      std::ostringstream message;
      message << "MakeHeightFieldMesh: " << axis << " samples must increase strictly, but sample "
              << i << " (" << samples[i] << ") follows " << samples[i - 1];
      throw std::invalid_argument(message.str());
    }
  }
}

std::vector<double> Uniform(double low, double high, double spacing) {
  const int count = static_cast<int>(std::ceil((high - low) / spacing - 1e-9)) + 1;
  std::vector<double> samples(count);
  for (int i = 0; i < count; ++i) samples[i] = low + i * spacing;
  return samples;
}

}  // namespace

TriangleMesh MakeHeightFieldMesh(const HeightFunction& height, const GridRegion& region) {
  if (!(region.spacing > 0) || !(region.spacing_y >= 0) || !(region.x_max > region.x_min) ||
      !(region.y_max > region.y_min)) {
    std::ostringstream message;
    message << "MakeHeightFieldMesh: need x_max > x_min, y_max > y_min and spacing > 0, got x ["
            << region.x_min << ", " << region.x_max << "], y [" << region.y_min << ", "
            << region.y_max << "], spacing " << region.spacing << ", spacing_y "
            << region.spacing_y;
    throw std::invalid_argument(message.str());
  }
  const double nx = (region.x_max - region.x_min) / region.spacing + 1;
  const double ny = (region.y_max - region.y_min) / region.y_spacing() + 1;
  if (nx * ny > kMaxSamples) {
    throw std::invalid_argument("MakeHeightFieldMesh: " + std::to_string(nx * ny) +
                                " samples is too many; enlarge the spacing or shrink the region");
  }
  return MakeHeightFieldMesh(height, Uniform(region.x_min, region.x_max, region.spacing),
                             Uniform(region.y_min, region.y_max, region.y_spacing()));
}

namespace {

// Builds the mesh; `sharp[i]` marks the cell between xs[i] and xs[i + 1] as a
// steep feature: its quads get their own vertices and face normals, and the
// normals on either side are not differenced across it.
TriangleMesh BuildMesh(const HeightFunction& height, const std::vector<double>& xs,
                       const std::vector<double>& ys, const std::vector<bool>& sharp) {
  if (!height) throw std::invalid_argument("MakeHeightFieldMesh: no height function");
  RequireIncreasing(xs, "x");
  RequireIncreasing(ys, "y");
  const int nx = static_cast<int>(xs.size());
  const int ny = static_cast<int>(ys.size());
  if (static_cast<long long>(nx) * ny > kMaxSamples) {
    throw std::invalid_argument("MakeHeightFieldMesh: " + std::to_string(nx) + "x" +
                                std::to_string(ny) +
                                " samples is too many; enlarge the spacing or shrink the region");
  }
  std::vector<double> z(static_cast<std::size_t>(nx) * ny);
  auto at = [&](int i, int j) -> double& { return z[static_cast<std::size_t>(j) * nx + i]; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double h = height(xs[i], ys[j]);
      if (!std::isfinite(h)) {
        std::ostringstream message;
        message << "MakeHeightFieldMesh: terrain height at (" << xs[i] << ", " << ys[j] << ") is "
                << h << ", expected a finite number";
        throw std::invalid_argument(message.str());
      }
      at(i, j) = h;
    }
  }
  auto position = [&](int i, int j) {
    return Eigen::Vector3f(static_cast<float>(xs[i]), static_cast<float>(ys[j]),
                           static_cast<float>(at(i, j)));
  };
  TriangleMesh mesh;
  mesh.positions.reserve(z.size());
  mesh.normals.reserve(z.size());
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int i0 = (i > 0 && !sharp[i - 1]) ? i - 1 : i;
      const int i1 = (i + 1 < nx && !sharp[i]) ? i + 1 : i;
      const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, ny - 1);
      const double dzdx = i1 > i0 ? (at(i1, j) - at(i0, j)) / (xs[i1] - xs[i0]) : 0.0;
      const double dzdy = (at(i, j1) - at(i, j0)) / (ys[j1] - ys[j0]);
      mesh.positions.push_back(position(i, j));
      mesh.normals.push_back(
          Eigen::Vector3f(static_cast<float>(-dzdx), static_cast<float>(-dzdy), 1.0f).normalized());
    }
  }
  mesh.indices.reserve(static_cast<std::size_t>(nx - 1) * (ny - 1) * 6);
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      if (sharp[i]) continue;
      const auto a = static_cast<std::uint32_t>(j * nx + i);
      const std::uint32_t b = a + 1;
      const auto c = static_cast<std::uint32_t>(a + nx);
      const std::uint32_t d = c + 1;
      mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
    }
  }
  // Steep cells: flat-shaded quads with their own vertices.
  for (int i = 0; i + 1 < nx; ++i) {
    if (!sharp[i]) continue;
    for (int j = 0; j + 1 < ny; ++j) {
      const Eigen::Vector3f corners[4] = {position(i, j), position(i + 1, j),
                                          position(i + 1, j + 1), position(i, j + 1)};
      Eigen::Vector3f normal = (corners[1] - corners[0]).cross(corners[3] - corners[0]);
      normal = normal.norm() > 0 ? normal.normalized() : Eigen::Vector3f::UnitZ();
      const auto first = static_cast<std::uint32_t>(mesh.positions.size());
      for (const auto& corner : corners) {
        mesh.positions.push_back(corner);
        mesh.normals.push_back(normal);
      }
      mesh.indices.insert(mesh.indices.end(),
                          {first, first + 1, first + 2, first, first + 2, first + 3});
    }
  }
  return mesh;
}

}  // namespace

TriangleMesh MakeHeightFieldMesh(const HeightFunction& height, const std::vector<double>& xs,
                                 const std::vector<double>& ys) {
  return BuildMesh(height, xs, ys, std::vector<bool>(xs.size(), false));
}

TriangleMesh MakeTerrainMesh(const TerrainSurface& surface, const std::vector<double>& xs,
                             const std::vector<double>& ys) {
  RequireIncreasing(xs, "x");
  // A vertical edge becomes a riser this wide: thin enough to look vertical,
  // wide enough that both sides sample their own block.
  constexpr double kRiserWidth = 1e-3;
  constexpr int kRampCells = 4;
  struct Feature {
    double begin, end;
  };
  std::vector<Feature> features;
  for (const auto& [begin, end] : surface.steep_x_intervals) {
    if (!(end >= begin) || !std::isfinite(begin) || !std::isfinite(end)) {
      std::ostringstream message;
      message << "MakeTerrainMesh: steep interval [" << begin << ", " << end
              << "] must be finite with end >= begin";
      throw std::invalid_argument(message.str());
    }
    Feature feature{begin, end};
    if (end - begin < kRiserWidth) {
      const double middle = 0.5 * (begin + end);
      feature = {middle - 0.5 * kRiserWidth, middle + 0.5 * kRiserWidth};
    }
    if (feature.begin > xs.front() && feature.end < xs.back()) features.push_back(feature);
  }
  std::sort(features.begin(), features.end(),
            [](const Feature& a, const Feature& b) { return a.begin < b.begin; });
  // Merge overlapping features, then weave them into the regular samples:
  // regular samples inside (or within a hair of) a feature are dropped.
  std::vector<Feature> merged;
  for (const Feature& feature : features) {
    if (!merged.empty() && feature.begin <= merged.back().end + kRiserWidth) {
      merged.back().end = std::max(merged.back().end, feature.end);
    } else {
      merged.push_back(feature);
    }
  }
  std::vector<double> samples;
  std::vector<bool> sharp;  // sharp[k]: the cell after samples[k]
  std::size_t next = 0;
  auto push = [&](double x, bool sharp_after) {
    if (!samples.empty() && x <= samples.back()) return;
    samples.push_back(x);
    sharp.push_back(sharp_after);
  };
  for (double x : xs) {
    while (next < merged.size() && merged[next].begin <= x + kRiserWidth) {
      const Feature& feature = merged[next++];
      const int cells = feature.end - feature.begin > 4 * kRiserWidth ? kRampCells : 1;
      for (int c = 0; c < cells; ++c) {
        push(feature.begin + (feature.end - feature.begin) * c / cells, true);
      }
      push(feature.end, false);
    }
    const bool inside_previous = next > 0 && x <= merged[next - 1].end + kRiserWidth;
    if (!inside_previous) push(x, false);
  }
  return BuildMesh(surface.height, samples, ys, sharp);
}

std::vector<double> GradedSamples(double centre, double half_extent, double fine,
                                  double fine_radius, double coarse, double growth) {
  if (!(fine > 0) || !(coarse >= fine) || !(growth > 1) || !(half_extent > 0) ||
      !(fine_radius >= 0) || !std::isfinite(centre)) {
    std::ostringstream message;
    message << "GradedSamples: need fine > 0, coarse >= fine, growth > 1, half_extent > 0, got "
               "fine "
            << fine << ", coarse " << coarse << ", growth " << growth << ", half_extent "
            << half_extent;
    throw std::invalid_argument(message.str());
  }
  // One side, as offsets from the centre: fine steps, then growing ones.
  std::vector<double> offsets = {0};
  const double fine_end = std::min(fine_radius, half_extent);
  while (offsets.back() + fine <= fine_end + 1e-9) offsets.push_back(offsets.back() + fine);
  double step = fine;
  while (offsets.back() < half_extent - 1e-9) {
    step = std::min(step * growth, coarse);
    offsets.push_back(offsets.back() + step);
  }
  std::vector<double> samples;
  samples.reserve(2 * offsets.size() - 1);
  for (auto offset = offsets.rbegin(); offset != offsets.rend(); ++offset) {
    samples.push_back(centre - *offset);
  }
  for (std::size_t k = 1; k < offsets.size(); ++k) samples.push_back(centre + offsets[k]);
  return samples;
}

}  // namespace marlo::render
