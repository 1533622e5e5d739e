#include "plants/terrain/terrain_checks.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace marlo::plants::terrain_checks {
namespace {

std::string Format(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

[[noreturn]] void Fail(const FieldLocator& locate, const std::string& field,
                       const std::string& what) {
  throw TerrainError(locate(field) + ": " + what);
}

void Finite(const FieldLocator& locate, const std::string& field, double value) {
  if (!std::isfinite(value))
    Fail(locate, field, "expected a finite number, found " + Format(value));
}

void InRange(const FieldLocator& locate, const std::string& field, double value, double low,
             double high, const std::string& unit) {
  Finite(locate, field, value);
  if (value < low || value > high) {
    Fail(locate, field,
         "expected a value in [" + Format(low) + ", " + Format(high) + "]" + unit + ", found " +
             Format(value));
  }
}

void Positive(const FieldLocator& locate, const std::string& field, double value) {
  Finite(locate, field, value);
  if (value <= 0) Fail(locate, field, "expected a value > 0, found " + Format(value));
}

void NonNegative(const FieldLocator& locate, const std::string& field, double value) {
  Finite(locate, field, value);
  if (value < 0) Fail(locate, field, "expected a value >= 0, found " + Format(value));
}

void Height(const FieldLocator& locate, double value) {
  InRange(locate, "height", value, -kMaxTerrainHeight, kMaxTerrainHeight, " m");
}

void Extent(const FieldLocator& locate, const std::string& field, double value) {
  InRange(locate, field, value, -kMaxTerrainExtent, kMaxTerrainExtent, " m");
}

void CheckWave(const FieldLocator& locate, const std::string& axis, double amplitude,
               double wavelength, double phase) {
  InRange(locate, "amplitude_" + axis, amplitude, 0, kMaxWaveAmplitude, " m");
  Positive(locate, "wavelength_" + axis, wavelength);
  Extent(locate, "wavelength_" + axis, wavelength);
  Finite(locate, "phase_" + axis, phase);
  const double steepness = 2 * std::numbers::pi * amplitude / wavelength;
  if (steepness > kMaxWaveSteepness) {
    Fail(locate, "amplitude_" + axis,
         "the wave is too steep: 2 pi amplitude / wavelength = " + Format(steepness) +
             ", expected <= " + Format(kMaxWaveSteepness) + " (45 deg)");
  }
}

}  // namespace

void Check(const FlatTerrain& terrain, const FieldLocator& locate) {
  Height(locate, terrain.height);
}

void Check(const SlopeTerrain& terrain, const FieldLocator& locate) {
  Height(locate, terrain.height);
  InRange(locate, "angle_deg", terrain.angle_deg, -kMaxSlopeDeg, kMaxSlopeDeg, " deg");
  InRange(locate, "heading_deg", terrain.heading_deg, -360, 360, " deg");
  Extent(locate, "start", terrain.start);
}

void Check(const WaveFieldTerrain& terrain, const FieldLocator& locate) {
  Height(locate, terrain.height);
  CheckWave(locate, "x", terrain.amplitude_x, terrain.wavelength_x, terrain.phase_x);
  CheckWave(locate, "y", terrain.amplitude_y, terrain.wavelength_y, terrain.phase_y);
  Extent(locate, "start", terrain.start);
  NonNegative(locate, "ramp_length", terrain.ramp_length);
  Extent(locate, "ramp_length", terrain.ramp_length);
}

void Check(const RandomBlocksTerrain& terrain, const FieldLocator& locate) {
  Height(locate, terrain.height);
  Extent(locate, "start", terrain.start);
  Positive(locate, "block_length", terrain.block_length);
  Positive(locate, "length", terrain.length);
  Extent(locate, "length", terrain.length);
  if (terrain.length / terrain.block_length > kMaxBlockCount) {
    Fail(locate, "length",
         "length / block_length = " + Format(terrain.length / terrain.block_length) +
             " blocks, expected at most " + Format(kMaxBlockCount));
  }
  InRange(locate, "max_step", terrain.max_step, 0, kMaxBlockHeight, " m");
  InRange(locate, "max_height", terrain.max_height, 0, kMaxBlockHeight, " m");
  NonNegative(locate, "ramp_length", terrain.ramp_length);
  if (terrain.ramp_length >= terrain.block_length) {
    Fail(locate, "ramp_length",
         "expected a ramp shorter than block_length " + Format(terrain.block_length) +
             " m (neighbouring ramps would overlap), found " + Format(terrain.ramp_length));
  }
}

}  // namespace marlo::plants::terrain_checks
