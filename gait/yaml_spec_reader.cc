#include "gait/yaml_spec_reader.h"

#include <cmath>
#include <sstream>

namespace marlo::gait {

void YamlSpecReader::Fail(const std::string& key, const std::string& what) const {
  throw SpecError(source_.string() + ": '" + key + "': " + what);
}

void YamlSpecReader::OnlyKeys(const YAML::Node& map, const std::string& where,
                              const std::set<std::string>& allowed) const {
  if (!map.IsMap()) Fail(where, "expected a mapping");
  for (const auto& entry : map) {
    const std::string key = entry.first.as<std::string>();
    if (!allowed.count(key)) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      Fail(where.empty() ? key : where + "." + key, "unknown key (expected one of: " + list + ")");
    }
  }
}

const YAML::Node YamlSpecReader::Required(const YAML::Node& map, const std::string& key,
                                          const std::string& path) const {
  const YAML::Node n = map[key];
  if (!n) Fail(path, "missing");
  return n;
}

double YamlSpecReader::Number(const YAML::Node& n, const std::string& path) const {
  if (!n.IsScalar()) Fail(path, "expected a number");
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    Fail(path, "expected a number, found '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) Fail(path, "expected a finite number, found '" + n.Scalar() + "'");
  return v;
}

double YamlSpecReader::Number(const YAML::Node& n, const std::string& path, double lo,
                              double hi) const {
  const double v = Number(n, path);
  if (v < lo || v > hi) {
    std::ostringstream m;
    m << "expected a value in [" << lo << ", " << hi << "], found " << v;
    Fail(path, m.str());
  }
  return v;
}

int YamlSpecReader::Integer(const YAML::Node& n, const std::string& path, int lo, int hi) const {
  if (!n.IsScalar()) Fail(path, "expected an integer");
  int v = 0;
  try {
    v = n.as<int>();
  } catch (const YAML::Exception&) {
    Fail(path, "expected an integer, found '" + n.Scalar() + "'");
  }
  if (v < lo || v > hi) {
    Fail(path, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                   "], found " + std::to_string(v));
  }
  return v;
}

std::string YamlSpecReader::Text(const YAML::Node& n, const std::string& path) const {
  if (!n.IsScalar()) Fail(path, "expected a string");
  return n.Scalar();
}

}  // namespace marlo::gait
