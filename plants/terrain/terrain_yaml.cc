#include "plants/terrain/terrain_yaml.h"

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "plants/terrain/terrain_checks.h"

namespace marlo::plants {
namespace {

std::string LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? " (line " + std::to_string(mark.line + 1) + ")" : "";
}

// Reads one mapping's keys, remembering which were read so that the rest can
// be reported as unknown.
class MappingReader {
 public:
  MappingReader(const YAML::Node& node, std::string source, std::string key_path)
      : node_(node), source_(std::move(source)), key_path_(std::move(key_path)) {}

  std::string Where(const std::string& key) const {
    const YAML::Node value = node_[key];
    return source_ + ": " + key_path_ + "." + key + (value ? LineOf(value) : LineOf(node_));
  }
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw TerrainError(Where(key) + ": " + what);
  }

  // The scalar text of `key`, or nullopt when absent.
  std::optional<std::string> Scalar(const std::string& key, const char* expected) {
    allowed_.insert(key);
    const YAML::Node value = node_[key];
    if (!value) return std::nullopt;
    if (!value.IsScalar())
      Fail(key, std::string("expected ") + expected + ", found a " + KindOf(value));
    return value.Scalar();
  }

  double Number(const std::string& key, double default_value) {
    if (!Scalar(key, "a number")) return default_value;
    try {
      return node_[key].as<double>();
    } catch (const YAML::Exception&) {
      Fail(key, "expected a number, found \"" + node_[key].Scalar() + "\"");
    }
  }

  bool Boolean(const std::string& key, bool default_value) {
    if (!Scalar(key, "true or false")) return default_value;
    try {
      return node_[key].as<bool>();
    } catch (const YAML::Exception&) {
      Fail(key, "expected true or false, found \"" + node_[key].Scalar() + "\"");
    }
  }

  std::uint64_t Unsigned(const std::string& key, std::uint64_t default_value) {
    const std::optional<std::string> text = Scalar(key, "a non-negative integer");
    if (!text) return default_value;
    const bool digits_only =
        !text->empty() && text->find_first_not_of("0123456789") == std::string::npos;
    try {
      if (digits_only) return node_[key].as<std::uint64_t>();
    } catch (const YAML::Exception&) {
    }
    Fail(key, "expected a non-negative integer (at most 2^64 - 1), found \"" + *text + "\"");
  }

  std::string Text(const std::string& key) {
    const std::optional<std::string> text = Scalar(key, "a string");
    if (!text) Fail(key, "missing key (expected one of: flat, slope, wave_field, random_blocks)");
    return *text;
  }

  void RejectUnknownKeys(const std::string& kind) const {
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      if (allowed_.count(key)) continue;
      std::string list;
      for (const std::string& k : allowed_) list += (list.empty() ? "" : ", ") + k;
      throw TerrainError(source_ + ": " + key_path_ + "." + key + LineOf(entry.first) +
                         ": unknown key for a " + kind + " terrain (expected: " + list + ")");
    }
  }

  terrain_checks::FieldLocator Locator() const {
    return [this](const std::string& field) { return Where(field); };
  }

 private:
  static std::string KindOf(const YAML::Node& node) {
    if (node.IsSequence()) return "sequence";
    if (node.IsMap()) return "mapping";
    if (node.IsNull()) return "null";
    return "scalar";
  }

  const YAML::Node& node_;
  std::string source_;
  std::string key_path_;
  std::set<std::string> allowed_;
};

YAML::Node LoadDocument(const std::string& text, const std::string& source_name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw TerrainError(source_name + ": YAML syntax error (line " +
                       std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
}

Terrain FromDocument(const YAML::Node& document, const std::string& source_name) {
  if (!document.IsMap() || !document["terrain"]) {
    throw TerrainError(source_name +
                       ": expected a mapping with the key 'terrain' at the top level");
  }
  for (const auto& entry : document) {
    const std::string key = entry.first.as<std::string>();
    if (key != "terrain") {
      throw TerrainError(source_name + ": " + key + LineOf(entry.first) +
                         ": unknown top-level key (a terrain file holds only 'terrain')");
    }
  }
  return TerrainFromYamlNode(document["terrain"], source_name, "terrain");
}

// The shortest text that reads back as the same double ("0.05", not
// "0.050000000000000003"): files written by ToYaml stay readable.
YAML::Node Number(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return YAML::Node(std::string(buffer, result.ptr));
}

}  // namespace

Terrain TerrainFromYamlNode(const YAML::Node& terrain, const std::string& source_name,
                            const std::string& key_path) {
  if (!terrain || !terrain.IsMap()) {
    throw TerrainError(source_name + ": " + key_path + (terrain ? LineOf(terrain) : "") +
                       ": expected a mapping with a 'type' key");
  }
  MappingReader in(terrain, source_name, key_path);
  const std::string type = in.Text("type");
  if (type == "flat") {
    FlatTerrain p;
    p.height = in.Number("height", p.height);
    in.RejectUnknownKeys(type);
    terrain_checks::Check(p, in.Locator());
    return Terrain::Flat(p.height);
  }
  if (type == "slope") {
    SlopeTerrain p;
    p.height = in.Number("height", p.height);
    p.angle_deg = in.Number("angle_deg", p.angle_deg);
    p.heading_deg = in.Number("heading_deg", p.heading_deg);
    p.start = in.Number("start", p.start);
    p.whole_plane = in.Boolean("whole_plane", p.whole_plane);
    in.RejectUnknownKeys(type);
    terrain_checks::Check(p, in.Locator());
    return Terrain::Slope(p);
  }
  if (type == "wave_field") {
    WaveFieldTerrain p;
    p.height = in.Number("height", p.height);
    p.amplitude_x = in.Number("amplitude_x", p.amplitude_x);
    p.wavelength_x = in.Number("wavelength_x", p.wavelength_x);
    p.phase_x = in.Number("phase_x", p.phase_x);
    p.amplitude_y = in.Number("amplitude_y", p.amplitude_y);
    p.wavelength_y = in.Number("wavelength_y", p.wavelength_y);
    p.phase_y = in.Number("phase_y", p.phase_y);
    p.start = in.Number("start", p.start);
    p.ramp_length = in.Number("ramp_length", p.ramp_length);
    in.RejectUnknownKeys(type);
    terrain_checks::Check(p, in.Locator());
    return Terrain::WaveField(p);
  }
  if (type == "random_blocks") {
    RandomBlocksTerrain p;
    p.height = in.Number("height", p.height);
    p.seed = in.Unsigned("seed", p.seed);
    p.start = in.Number("start", p.start);
    p.length = in.Number("length", p.length);
    p.block_length = in.Number("block_length", p.block_length);
    p.max_step = in.Number("max_step", p.max_step);
    p.max_height = in.Number("max_height", p.max_height);
    p.ramp_length = in.Number("ramp_length", p.ramp_length);
    in.RejectUnknownKeys(type);
    terrain_checks::Check(p, in.Locator());
    return Terrain::RandomBlocks(p);
  }
  in.Fail("type", "unknown terrain type \"" + type +
                      "\" (expected one of: flat, slope, wave_field, random_blocks)");
}

YAML::Node TerrainToYamlNode(const Terrain& terrain) {
  YAML::Node node;
  node["type"] = TerrainKindName(terrain.kind());
  switch (terrain.kind()) {
    case TerrainKind::kFlat:
      node["height"] = Number(terrain.flat().height);
      break;
    case TerrainKind::kSlope: {
      const SlopeTerrain& p = terrain.slope();
      node["height"] = Number(p.height);
      node["angle_deg"] = Number(p.angle_deg);
      node["heading_deg"] = Number(p.heading_deg);
      node["start"] = Number(p.start);
      node["whole_plane"] = p.whole_plane;
      break;
    }
    case TerrainKind::kWaveField: {
      const WaveFieldTerrain& p = terrain.wave_field();
      node["height"] = Number(p.height);
      node["amplitude_x"] = Number(p.amplitude_x);
      node["wavelength_x"] = Number(p.wavelength_x);
      node["phase_x"] = Number(p.phase_x);
      node["amplitude_y"] = Number(p.amplitude_y);
      node["wavelength_y"] = Number(p.wavelength_y);
      node["phase_y"] = Number(p.phase_y);
      node["start"] = Number(p.start);
      node["ramp_length"] = Number(p.ramp_length);
      break;
    }
    case TerrainKind::kRandomBlocks: {
      const RandomBlocksTerrain& p = terrain.random_blocks();
      node["height"] = Number(p.height);
      node["seed"] = p.seed;
      node["start"] = Number(p.start);
      node["length"] = Number(p.length);
      node["block_length"] = Number(p.block_length);
      node["max_step"] = Number(p.max_step);
      node["max_height"] = Number(p.max_height);
      node["ramp_length"] = Number(p.ramp_length);
      break;
    }
  }
  return node;
}

Terrain Terrain::FromYamlFile(const std::filesystem::path& file) {
  const std::string source = file.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw TerrainError(
        source + ": cannot read the terrain file: " +
        (std::filesystem::exists(file, error) ? "not a regular file" : "no such file"));
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return FromDocument(LoadDocument(text.str(), source), source);
}

Terrain Terrain::FromYamlString(const std::string& text, const std::string& source_name) {
  return FromDocument(LoadDocument(text, source_name), source_name);
}

std::string Terrain::ToYaml() const {
  YAML::Node document;
  document["terrain"] = TerrainToYamlNode(*this);
  YAML::Emitter out;
  out << document;
  return std::string(out.c_str()) + "\n";
}

}  // namespace marlo::plants
