#pragma once
// The range checks of each terrain kind, shared by the C++ factories and the
// YAML reader so that both enforce the same rules (docs/terrain.md). Each
// throws TerrainError with `locate(field)` in front of the reason, so the YAML
// reader can name the file, key and line and the factories the function.

#include <functional>
#include <string>

#include "plants/terrain/terrain.h"

namespace marlo::plants::terrain_checks {

using FieldLocator = std::function<std::string(const std::string& field)>;

inline constexpr double kMaxSlopeDeg = 25;
inline constexpr double kMaxWaveAmplitude = 0.5;  // m
// Steepest allowed wave, 2 pi A / L: 45 deg.
inline constexpr double kMaxWaveSteepness = 1.0;
inline constexpr double kMaxBlockHeight = 1.0;  // m
inline constexpr double kMaxBlockCount = 1e6;
// |height| and |start| (and a wave's phase): far beyond any walk (an hour at
// 2 m/s is 7.2 km), and small enough that positions near them keep the
// millimetres contact needs (a double near 1e300 has no metres left).
inline constexpr double kMaxTerrainHeight = 1e3;  // m
inline constexpr double kMaxTerrainExtent = 1e5;  // m

void Check(const FlatTerrain& terrain, const FieldLocator& locate);
void Check(const SlopeTerrain& terrain, const FieldLocator& locate);
void Check(const WaveFieldTerrain& terrain, const FieldLocator& locate);
void Check(const RandomBlocksTerrain& terrain, const FieldLocator& locate);

}  // namespace marlo::plants::terrain_checks
