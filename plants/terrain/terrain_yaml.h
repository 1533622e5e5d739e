#pragma once
// The terrain block of a YAML document as a yaml-cpp node, for files that
// embed it (scenario files): Terrain::FromYamlFile reads a document whose only
// key is `terrain`; a scenario reader hands its own `terrain` node here. Kept
// apart from terrain.h so that users of Terrain need no yaml-cpp.

#include <yaml-cpp/yaml.h>

#include <string>

#include "plants/terrain/terrain.h"

namespace marlo::plants {

// Reads the value of a `terrain:` key: a mapping with `type` and that kind's
// keys (docs/terrain.md). Messages start with `source_name` (the file path)
// and name keys as `key_path`.key, e.g. "scenario.terrain.amplitude_x".
// Throws TerrainError.
Terrain TerrainFromYamlNode(const YAML::Node& terrain, const std::string& source_name,
                            const std::string& key_path = "terrain");

// The mapping TerrainFromYamlNode reads back into an equal Terrain (every key
// written, defaults included).
YAML::Node TerrainToYamlNode(const Terrain& terrain);

}  // namespace marlo::plants
