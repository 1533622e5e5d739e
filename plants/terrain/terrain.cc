#include "plants/terrain/terrain.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "plants/terrain/terrain_checks.h"

namespace marlo::plants {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

double Radians(double degrees) { return degrees * std::numbers::pi / 180; }

terrain_checks::FieldLocator FactoryLocator(const std::string& factory) {
  return [factory](const std::string& field) { return "Terrain::" + factory + ": " + field; };
}

// Smoothstep on [0, 1]: C1, so normals do not jump where a ramp begins.
double SmoothStep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}
double SmoothStepSlope(double t) { return t <= 0 || t >= 1 ? 0.0 : 6 * t * (1 - t); }

// Uniform in [-1, 1] from the 53 high bits: std::mt19937_64's output is fixed
// by the standard, unlike std::uniform_real_distribution's, so a seed gives the
// same blocks with any standard library.
double UniformSigned(std::mt19937_64& generator) {
  const double unit = static_cast<double>(generator() >> 11) * 0x1.0p-53;
  return 2 * unit - 1;
}

struct SlopeFrame {
  double along;  // distance along the heading
  Eigen::Vector2d heading;
};

SlopeFrame AlongHeading(const SlopeTerrain& s, double x, double y) {
  const Eigen::Vector2d heading(std::cos(Radians(s.heading_deg)), std::sin(Radians(s.heading_deg)));
  return {heading.x() * x + heading.y() * y, heading};
}

}  // namespace

const char* TerrainKindName(TerrainKind kind) {
  switch (kind) {
    case TerrainKind::kFlat:
      return "flat";
    case TerrainKind::kSlope:
      return "slope";
    case TerrainKind::kWaveField:
      return "wave_field";
    case TerrainKind::kRandomBlocks:
      return "random_blocks";
  }
  return "unknown";
}

Terrain::Terrain(Parameters parameters) : parameters_(std::move(parameters)) {
  if (const auto* blocks = std::get_if<RandomBlocksTerrain>(&parameters_)) {
    const auto count = static_cast<std::size_t>(std::ceil(blocks->length / blocks->block_length));
    std::mt19937_64 generator(blocks->seed);
    double previous = 0;  // relative to blocks->height
    block_heights_.reserve(count);
    edges_.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
      const double next = std::clamp(previous + blocks->max_step * UniformSigned(generator),
                                     -blocks->max_height, blocks->max_height);
      block_heights_.push_back(blocks->height + next);
      edges_.push_back({blocks->start + static_cast<double>(i) * blocks->block_length,
                        blocks->height + previous, blocks->height + next, blocks->ramp_length});
      previous = next;
    }
  }
}

Terrain Terrain::Flat(double height) {
  const FlatTerrain parameters{height};
  terrain_checks::Check(parameters, FactoryLocator("Flat"));
  return Terrain(parameters);
}

Terrain Terrain::Slope(const SlopeTerrain& parameters) {
  terrain_checks::Check(parameters, FactoryLocator("Slope"));
  return Terrain(parameters);
}

Terrain Terrain::WaveField(const WaveFieldTerrain& parameters) {
  terrain_checks::Check(parameters, FactoryLocator("WaveField"));
  return Terrain(parameters);
}

Terrain Terrain::RandomBlocks(const RandomBlocksTerrain& parameters) {
  terrain_checks::Check(parameters, FactoryLocator("RandomBlocks"));
  return Terrain(parameters);
}

TerrainKind Terrain::kind() const { return static_cast<TerrainKind>(parameters_.index()); }

namespace {
template <typename T>
const T& Get(
    const std::variant<FlatTerrain, SlopeTerrain, WaveFieldTerrain, RandomBlocksTerrain>& v,
    TerrainKind wanted, TerrainKind actual) {
  const T* p = std::get_if<T>(&v);
  if (p == nullptr) {
    throw std::logic_error(std::string("Terrain: asked for the ") + TerrainKindName(wanted) +
                           " parameters of a " + TerrainKindName(actual) + " terrain");
  }
  return *p;
}
}  // namespace

const FlatTerrain& Terrain::flat() const {
  return Get<FlatTerrain>(parameters_, TerrainKind::kFlat, kind());
}
const SlopeTerrain& Terrain::slope() const {
  return Get<SlopeTerrain>(parameters_, TerrainKind::kSlope, kind());
}
const WaveFieldTerrain& Terrain::wave_field() const {
  return Get<WaveFieldTerrain>(parameters_, TerrainKind::kWaveField, kind());
}
const RandomBlocksTerrain& Terrain::random_blocks() const {
  return Get<RandomBlocksTerrain>(parameters_, TerrainKind::kRandomBlocks, kind());
}

double Terrain::Height(double x, double y) const {
  switch (kind()) {
    case TerrainKind::kFlat:
      return flat().height;
    case TerrainKind::kSlope: {
      const SlopeTerrain& s = slope();
      const double run = AlongHeading(s, x, y).along - s.start;
      const double rising = s.whole_plane ? run : std::max(run, 0.0);
      return s.height + std::tan(Radians(s.angle_deg)) * rising;
    }
    case TerrainKind::kWaveField: {
      const WaveFieldTerrain& w = wave_field();
      if (x < w.start) return w.height;
      const double fade = w.ramp_length > 0 ? SmoothStep((x - w.start) / w.ramp_length) : 1.0;
      const double waves =
          w.amplitude_x * std::sin(kTwoPi * (x - w.start) / w.wavelength_x + w.phase_x) +
          w.amplitude_y * std::sin(kTwoPi * y / w.wavelength_y + w.phase_y);
      return w.height + fade * waves;
    }
    case TerrainKind::kRandomBlocks: {
      const RandomBlocksTerrain& b = random_blocks();
      const double u = (x - b.start) / b.block_length;
      // The edge nearest x, and whether x lies on its ramp.
      const double nearest = std::round(u);
      if (b.ramp_length > 0 && nearest >= 0 && nearest < static_cast<double>(edges_.size())) {
        const StepEdge& edge = edges_[static_cast<std::size_t>(nearest)];
        const double t = (x - edge.x) / b.ramp_length + 0.5;
        if (t > 0 && t < 1) return edge.before + (edge.after - edge.before) * SmoothStep(t);
      }
      // The division can land a hair on the wrong side of an edge; the edge
      // positions themselves decide (a block includes its leading edge).
      const double guess = std::clamp(std::floor(u), -1.0, static_cast<double>(edges_.size() - 1));
      auto block = static_cast<std::ptrdiff_t>(guess);
      const auto last = static_cast<std::ptrdiff_t>(edges_.size()) - 1;
      if (block >= 0 && x < edges_[static_cast<std::size_t>(block)].x) --block;
      if (block < last && x >= edges_[static_cast<std::size_t>(block + 1)].x) ++block;
      return block < 0 ? b.height : block_heights_[static_cast<std::size_t>(block)];
    }
  }
  return 0;
}

Eigen::Vector2d Terrain::Gradient(double x, double y) const {
  switch (kind()) {
    case TerrainKind::kFlat:
      return Eigen::Vector2d::Zero();
    case TerrainKind::kSlope: {
      const SlopeTerrain& s = slope();
      const SlopeFrame frame = AlongHeading(s, x, y);
      if (!s.whole_plane && frame.along < s.start) return Eigen::Vector2d::Zero();
      return std::tan(Radians(s.angle_deg)) * frame.heading;
    }
    case TerrainKind::kWaveField: {
      const WaveFieldTerrain& w = wave_field();
      if (x < w.start) return Eigen::Vector2d::Zero();
      const double t = w.ramp_length > 0 ? (x - w.start) / w.ramp_length : 1.0;
      const double fade = w.ramp_length > 0 ? SmoothStep(t) : 1.0;
      const double fade_slope = w.ramp_length > 0 ? SmoothStepSlope(t) / w.ramp_length : 0.0;
      const double kx = kTwoPi / w.wavelength_x, ky = kTwoPi / w.wavelength_y;
      const double arg_x = kx * (x - w.start) + w.phase_x, arg_y = ky * y + w.phase_y;
      const double waves = w.amplitude_x * std::sin(arg_x) + w.amplitude_y * std::sin(arg_y);
      return {fade_slope * waves + fade * w.amplitude_x * kx * std::cos(arg_x),
              fade * w.amplitude_y * ky * std::cos(arg_y)};
    }
    case TerrainKind::kRandomBlocks: {
      const RandomBlocksTerrain& b = random_blocks();
      if (b.ramp_length <= 0) return Eigen::Vector2d::Zero();
      const double nearest = std::round((x - b.start) / b.block_length);
      if (nearest < 0 || nearest >= static_cast<double>(edges_.size()))
        return Eigen::Vector2d::Zero();
      const StepEdge& edge = edges_[static_cast<std::size_t>(nearest)];
      const double t = (x - edge.x) / b.ramp_length + 0.5;
      return {(edge.after - edge.before) * SmoothStepSlope(t) / b.ramp_length, 0.0};
    }
  }
  return Eigen::Vector2d::Zero();
}

Eigen::Vector3d Terrain::Normal(double x, double y) const {
  const Eigen::Vector2d g = Gradient(x, y);
  return Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized();
}

double Terrain::SuggestedSampleSpacing() const {
  switch (kind()) {
    case TerrainKind::kFlat:
      return 1.0;
    case TerrainKind::kSlope:
      return 0.25;
    case TerrainKind::kWaveField: {
      const WaveFieldTerrain& w = wave_field();
      double spacing = 0.25;
      if (w.amplitude_x > 0) spacing = std::min(spacing, w.wavelength_x / 16);
      if (w.amplitude_y > 0) spacing = std::min(spacing, w.wavelength_y / 16);
      if (w.ramp_length > 0) spacing = std::min(spacing, w.ramp_length / 4);
      return spacing;
    }
    case TerrainKind::kRandomBlocks: {
      const RandomBlocksTerrain& b = random_blocks();
      // Vertices on each ramp, but no finer than 1 cm: a grid renderer shows
      // a vertical edge as a ramp one spacing wide anyway.
      const double ramp = b.ramp_length > 0 ? std::max(b.ramp_length / 2, 0.01) : 0.02;
      return std::min(b.block_length / 8, ramp);
    }
  }
  return 0.25;
}

bool Terrain::operator==(const Terrain& other) const { return parameters_ == other.parameters_; }

}  // namespace marlo::plants
