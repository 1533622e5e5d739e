#pragma once
// Reading hand-written YAML specs (gait library specs, policy training specs)
// with errors that name the file and the key path and say what was expected:
// "spec.yaml: 'speed.step': expected a value in [1e-06, 2.4], found 0".

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>
#include <string>

#include "gait/spec_error.h"

namespace marlo::gait {

class YamlSpecReader {
 public:
  explicit YamlSpecReader(std::filesystem::path source) : source_(std::move(source)) {}
  const std::filesystem::path& source() const { return source_; }

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;
  // Refuses keys of `map` not in `allowed`, naming where.key.
  void OnlyKeys(const YAML::Node& map, const std::string& where,
                const std::set<std::string>& allowed) const;
  const YAML::Node Required(const YAML::Node& map, const std::string& key,
                            const std::string& path) const;
  double Number(const YAML::Node& n, const std::string& path) const;
  double Number(const YAML::Node& n, const std::string& path, double lo, double hi) const;
  int Integer(const YAML::Node& n, const std::string& path, int lo, int hi) const;
  std::string Text(const YAML::Node& n, const std::string& path) const;

 private:
  std::filesystem::path source_;
};

}  // namespace marlo::gait
