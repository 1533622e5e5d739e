#include "apps/marlo_sim/scenario_yaml.h"

#include <cmath>
#include <map>
#include <sstream>
#include <vector>

namespace marlo::sim {

namespace fs = std::filesystem;

namespace {

std::string LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? " (line " + std::to_string(mark.line + 1) + ")" : "";
}

}  // namespace

const char* YamlKindOf(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "mapping";
    case YAML::NodeType::Sequence:
      return "list";
    case YAML::NodeType::Scalar:
      return "scalar";
    case YAML::NodeType::Null:
      return "null";
    default:
      return "nothing";
  }
}

std::string ScenarioNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void ScenarioReader::Fail(const std::string& path, const YAML::Node& node,
                          const std::string& what) const {
  throw ScenarioError(source_ + ": " + path + LineOf(node) + ": " + what);
}

void ScenarioReader::CheckKeys(const YAML::Node& map, const std::string& path,
                               const std::set<std::string>& allowed) const {
  // A key given twice is reported too (YAML keeps one of them without a word).
  std::map<std::string, YAML::Node> seen;
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    if (const auto first = seen.find(key); first != seen.end()) {
      Fail(Join(path, key), entry.first,
           "duplicated key (first given" + LineOf(first->second) + ")");
    }
    seen.emplace(key, entry.first);
    if (!allowed.count(key)) {
      std::string list;
      for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
      Fail(Join(path, key), entry.first, "unknown key; expected one of: " + list);
    }
  }
}

void ScenarioReader::RequireMap(const YAML::Node& node, const std::string& path) const {
  if (!node.IsMap()) {
    Fail(path, node, std::string("expected a mapping, found a ") + YamlKindOf(node));
  }
}

double ScenarioReader::Double(const YAML::Node& node, const std::string& path) const {
  if (!node.IsScalar()) {
    Fail(path, node, std::string("expected a number, found a ") + YamlKindOf(node));
  }
  double value = 0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    Fail(path, node, "expected a number, found \"" + node.Scalar() + "\"");
  }
  if (!std::isfinite(value)) Fail(path, node, "expected a finite number, found " + node.Scalar());
  return value;
}

double ScenarioReader::Range(const YAML::Node& node, const std::string& path, double lo, double hi,
                             const std::string& unit, bool open_low) const {
  const double value = Double(node, path);
  const bool low_ok = open_low ? value > lo : value >= lo;
  if (!low_ok || value > hi) {
    Fail(path, node,
         "expected a number in " + std::string(open_low ? "(" : "[") + ScenarioNumber(lo) + ", " +
             ScenarioNumber(hi) + "]" + (unit.empty() ? "" : " " + unit) + ", found " +
             node.Scalar());
  }
  return value;
}

std::string ScenarioReader::String(const YAML::Node& node, const std::string& path) const {
  if (!node.IsScalar()) {
    Fail(path, node, std::string("expected a string, found a ") + YamlKindOf(node));
  }
  return node.Scalar();
}

std::string ScenarioReader::Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

fs::path ScenarioReader::ResolveFile(const YAML::Node& node, const std::string& key,
                                     const fs::path& base_dir, const fs::path& models_dir) const {
  const fs::path given = String(node, key);
  if (given.empty()) Fail(key, node, "expected a file path, found an empty string");
  std::vector<fs::path> tried;
  if (given.is_absolute()) {
    tried.push_back(given);
  } else {
    tried.push_back(base_dir / given);
    tried.push_back(models_dir / given);
  }
  for (const fs::path& candidate : tried) {
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) return candidate.lexically_normal();
  }
  std::string list;
  for (const fs::path& candidate : tried)
    list += (list.empty() ? "" : ", ") + candidate.lexically_normal().string();
  Fail(key, node, "file not found: \"" + given.string() + "\" (tried " + list + ")");
}

fs::path ScenarioReader::DefaultFile(const fs::path& models_dir, const fs::path& relative,
                                     const std::string& key) const {
  const fs::path path = (models_dir / relative).lexically_normal();
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    throw ScenarioError(source_ + ": " + key + ": not given, and the default " + path.string() +
                        " does not exist (set " + key + " or MARLO_MODELS_DIR)");
  }
  return path;
}

}  // namespace marlo::sim
