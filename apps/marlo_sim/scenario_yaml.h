#pragma once
// The YAML reading helpers of the scenario files (apps/marlo_sim/scenario.h,
// controller_scenario.h): every error a ScenarioError that starts with the
// file and names the key path and line.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>

namespace marlo::sim {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "mapping", "list", "scalar", "null" or "nothing".
const char* YamlKindOf(const YAML::Node& node);
// A number as a message shows it (%g-like: 1e+308, not 309 digits).
std::string ScenarioNumber(double value);

// Where a value is, for messages: "<source>: <key path> (line N)".
class ScenarioReader {
 public:
  explicit ScenarioReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const std::string& path, const YAML::Node& node,
                         const std::string& what) const;
  // Reports the keys of `map` (at `path`) that are not in `allowed`.
  void CheckKeys(const YAML::Node& map, const std::string& path,
                 const std::set<std::string>& allowed) const;
  void RequireMap(const YAML::Node& node, const std::string& path) const;
  double Double(const YAML::Node& node, const std::string& path) const;
  // A number in [lo, hi] (or (lo, hi] with open_low), with a unit for messages.
  double Range(const YAML::Node& node, const std::string& path, double lo, double hi,
               const std::string& unit, bool open_low = false) const;
  std::string String(const YAML::Node& node, const std::string& path) const;
  static std::string Join(const std::string& path, const std::string& key);
  const std::string& source() const { return source_; }

  // A relative path is looked up next to the scenario first, then in models/.
  std::filesystem::path ResolveFile(const YAML::Node& node, const std::string& key,
                                    const std::filesystem::path& base_dir,
                                    const std::filesystem::path& models_dir) const;
  // models_dir / relative, which must exist (the default of `key`).
  std::filesystem::path DefaultFile(const std::filesystem::path& models_dir,
                                    const std::filesystem::path& relative,
                                    const std::string& key) const;

 private:
  std::string source_;
};

}  // namespace marlo::sim
