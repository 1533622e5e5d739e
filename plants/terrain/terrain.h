#pragma once
// The ground, as a height function z = Height(x, y) in the world frame (x
// forward, y left, z up), shared by the simulator's contact model, the
// renderer and gait design. Four kinds (docs/terrain.md has the YAML schema
// and figures):
//
//   flat           z = height
//   slope          flat at `height` until `start` along the heading, then a
//                  plane rising at angle_deg (negative: falling); or, with
//                  whole_plane, one plane through (start, height) everywhere
//   wave_field     height + w(x) (A_x sin(2 pi (x - start)/L_x + phase_x)
//                                + A_y sin(2 pi y / L_y + phase_y)),
//                  w ramping smoothly from 0 at x = start to 1 at start + ramp_length
//   random_blocks  steps in x: blocks of block_length from `start`, each block's
//                  height a seeded random walk (change per edge within
//                  +-max_step, total within +-max_height of `height`); each edge
//                  is a smooth ramp ramp_length long, or vertical if 0
//
// A Terrain is a value: copy it, compare it, write it back with ToYaml.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace marlo::plants {

// Every terrain error: bad YAML, unknown keys, wrong types, values out of
// range. The message starts with the source (file path) and names the key,
// e.g. "models/terrains/x.yaml: terrain.angle_deg (line 3): expected a value
// in [-25, 25] deg, found 30".
class TerrainError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class TerrainKind { kFlat, kSlope, kWaveField, kRandomBlocks };

// "flat", "slope", "wave_field", "random_blocks": the YAML `type` values.
const char* TerrainKindName(TerrainKind kind);

struct FlatTerrain {
  double height = 0;  // m
  bool operator==(const FlatTerrain&) const = default;
};

struct SlopeTerrain {
  double height = 0;       // m, height of the flat part (and of the plane at `start`)
  double angle_deg = 0;    // positive rises along the heading; |angle| <= 25
  double heading_deg = 0;  // direction of the heading about +z from +x (0: the slope runs along x)
  double start = 0;        // m along the heading where the slope begins
  bool whole_plane = false;  // true: no flat part, the plane extends everywhere
  bool operator==(const SlopeTerrain&) const = default;
};

struct WaveFieldTerrain {
  double height = 0;                                      // m, mean height
  double amplitude_x = 0, wavelength_x = 2, phase_x = 0;  // m, m, rad; waves along x (walking)
  double amplitude_y = 0, wavelength_y = 2, phase_y = 0;  // m, m, rad; waves along y (lateral)
  double start = 0;                                       // m: flat at `height` for x < start
  double ramp_length = 0;  // m: the waves fade in over [start, start + ramp_length]
  bool operator==(const WaveFieldTerrain&) const = default;
};

struct RandomBlocksTerrain {
  double height = 0;  // m, height before the first block
  std::uint64_t seed = 1;
  double start = 1;           // m, x of the first block's leading edge
  double length = 20;         // m of blocks; the last block's height continues beyond
  double block_length = 0.5;  // m
  double max_step = 0.05;     // m, |height change| at one edge
  double max_height = 0.1;    // m, |block height - height|
  double ramp_length = 0.02;  // m, width of each edge's smooth ramp (0: vertical)
  bool operator==(const RandomBlocksTerrain&) const = default;
};

// One edge between two random blocks: the height goes from `before` to
// `after` across [x - ramp_length/2, x + ramp_length/2] (at x exactly if the
// ramp length is 0).
struct StepEdge {
  double x = 0;
  double before = 0, after = 0;
  double ramp_length = 0;
};

class Terrain {
 public:
  Terrain() = default;  // flat at z = 0

  // Each checks its parameters and throws TerrainError naming the bad field.
  static Terrain Flat(double height = 0);
  static Terrain Slope(const SlopeTerrain& parameters);
  static Terrain WaveField(const WaveFieldTerrain& parameters);
  static Terrain RandomBlocks(const RandomBlocksTerrain& parameters);

  // A YAML document with one top-level key `terrain` (docs/terrain.md).
  static Terrain FromYamlFile(const std::filesystem::path& file);
  static Terrain FromYamlString(const std::string& text, const std::string& source_name);
  // The document FromYamlString reads back into an equal Terrain.
  std::string ToYaml() const;

  TerrainKind kind() const;
  // The parameters of the kind it is; throws std::logic_error for another kind.
  const FlatTerrain& flat() const;
  const SlopeTerrain& slope() const;
  const WaveFieldTerrain& wave_field() const;
  const RandomBlocksTerrain& random_blocks() const;

  double Height(double x, double y) const;
  // (dh/dx, dh/dy). Zero on the flat treads of vertical-edged blocks, and
  // there is no gradient at a vertical edge itself: the flat side's is given.
  // At a slope's kink (s = start) the sloped side's.
  Eigen::Vector2d Gradient(double x, double y) const;
  // Unit, upward: (-dh/dx, -dh/dy, 1) normalized.
  Eigen::Vector3d Normal(double x, double y) const;

  // Random blocks: every edge in x order (empty for the other kinds), for
  // renderers that want sharp steps and for tests.
  const std::vector<StepEdge>& StepEdges() const { return edges_; }
  // A grid spacing that resolves the terrain's features (waves, ramps, blocks).
  double SuggestedSampleSpacing() const;

  bool operator==(const Terrain& other) const;

 private:
  using Parameters = std::variant<FlatTerrain, SlopeTerrain, WaveFieldTerrain, RandomBlocksTerrain>;
  explicit Terrain(Parameters parameters);

  Parameters parameters_ = FlatTerrain{};
  // Random blocks: block i spans [start + i L, start + (i+1) L); its height,
  // generated once from the seed.
  std::vector<double> block_heights_;
  std::vector<StepEdge> edges_;
};

}  // namespace marlo::plants
