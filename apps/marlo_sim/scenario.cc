#include "apps/marlo_sim/scenario.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "plants/model/models_folder.h"
#include "plants/terrain/terrain_yaml.h"

namespace marlo::sim {
namespace {

namespace fs = std::filesystem;

std::string LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? " (line " + std::to_string(mark.line + 1) + ")" : "";
}

const char* KindOf(const YAML::Node& node) {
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

std::string Number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Where a value is, for messages: "<source>: <key path> (line N)".
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const std::string& path, const YAML::Node& node,
                         const std::string& what) const {
    throw ScenarioError(source_ + ": " + path + LineOf(node) + ": " + what);
  }

  // Reports the keys of `map` (at `path`) that are not in `allowed`.
  void CheckKeys(const YAML::Node& map, const std::string& path,
                 const std::set<std::string>& allowed) const {
    for (const auto& entry : map) {
      const std::string key = entry.first.Scalar();
      if (!allowed.count(key)) {
        std::string list;
        for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
        Fail(Join(path, key), entry.first, "unknown key; expected one of: " + list);
      }
    }
  }

  void RequireMap(const YAML::Node& node, const std::string& path) const {
    if (!node.IsMap()) Fail(path, node, std::string("expected a mapping, found a ") + KindOf(node));
  }

  double Double(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar())
      Fail(path, node, std::string("expected a number, found a ") + KindOf(node));
    double value = 0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      Fail(path, node, "expected a number, found \"" + node.Scalar() + "\"");
    }
    if (!std::isfinite(value)) Fail(path, node, "expected a finite number, found " + node.Scalar());
    return value;
  }

  // A number in [lo, hi] (or (lo, hi] with open_low), with a unit for messages.
  double Range(const YAML::Node& node, const std::string& path, double lo, double hi,
               const std::string& unit, bool open_low = false) const {
    const double value = Double(node, path);
    const bool low_ok = open_low ? value > lo : value >= lo;
    if (!low_ok || value > hi) {
      Fail(path, node,
           "expected a number in " + std::string(open_low ? "(" : "[") + Number(lo) + ", " +
               Number(hi) + "]" + (unit.empty() ? "" : " " + unit) + ", found " + node.Scalar());
    }
    return value;
  }

  std::string String(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar())
      Fail(path, node, std::string("expected a string, found a ") + KindOf(node));
    return node.Scalar();
  }

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

// A relative path is looked up next to the scenario first, then in models/.
fs::path ResolveFile(const Reader& reader, const YAML::Node& node, const std::string& key,
                     const fs::path& base_dir, const fs::path& models_dir) {
  const fs::path given = reader.String(node, key);
  if (given.empty()) reader.Fail(key, node, "expected a file path, found an empty string");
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
  reader.Fail(key, node, "file not found: \"" + given.string() + "\" (tried " + list + ")");
}

fs::path DefaultFile(const Reader& reader, const fs::path& models_dir, const fs::path& relative,
                     const std::string& key) {
  const fs::path path = (models_dir / relative).lexically_normal();
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    throw ScenarioError(reader.source() + ": " + key + ": not given, and the default " +
                        path.string() + " does not exist (set " + key + " or MARLO_MODELS_DIR)");
  }
  return path;
}

std::vector<diagrams::SpeedSegment> ReadSpeedProfile(const Reader& reader, const YAML::Node& list) {
  const std::string path = "speed_profile";
  if (!list.IsSequence() || list.size() == 0) {
    reader.Fail(path, list,
                std::string("expected a non-empty list of {start, speed}, found a ") +
                    (list.IsSequence() ? "empty list" : KindOf(list)));
  }
  std::vector<diagrams::SpeedSegment> profile;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    const std::string at = path + "[" + std::to_string(i) + "]";
    reader.RequireMap(item, at);
    reader.CheckKeys(item, at, {"start", "speed"});
    for (const char* key : {"start", "speed"}) {
      if (!item[key]) reader.Fail(at, item, std::string("missing key '") + key + "'");
    }
    diagrams::SpeedSegment segment;
    segment.start = reader.Range(item["start"], at + ".start", 0, kMaxScenarioDuration, "s");
    segment.speed =
        reader.Range(item["speed"], at + ".speed", -kMaxScenarioSpeed, kMaxScenarioSpeed, "m/s");
    if (i == 0 && segment.start != 0) {
      reader.Fail(at + ".start", item["start"],
                  "the profile must start at 0 s, found " + item["start"].Scalar());
    }
    if (i > 0 && !(segment.start > profile.back().start)) {
      reader.Fail(at + ".start", item["start"],
                  "expected a start after the previous segment's " + Number(profile.back().start) +
                      " s, found " + item["start"].Scalar());
    }
    profile.push_back(segment);
  }
  return profile;
}

Eigen::Vector3d DirectionVector(const Reader& reader, const YAML::Node& node,
                                const std::string& path) {
  static const std::map<std::string, Eigen::Vector3d> kDirections = {
      {"forward", Eigen::Vector3d::UnitX()},
      {"backward", -Eigen::Vector3d::UnitX()},
      {"left", Eigen::Vector3d::UnitY()},
      {"right", -Eigen::Vector3d::UnitY()}};
  const std::string name = reader.String(node, path);
  const auto found = kDirections.find(name);
  if (found == kDirections.end()) {
    reader.Fail(path, node, "expected forward, backward, left or right, found \"" + name + "\"");
  }
  return found->second;
}

std::vector<diagrams::Push> ReadPushes(const Reader& reader, const YAML::Node& list,
                                       double duration, bool planar) {
  const std::string path = "pushes";
  if (list.IsNull()) return {};
  if (!list.IsSequence()) {
    reader.Fail(path, list, std::string("expected a list of pushes, found a ") + KindOf(list));
  }
  std::vector<diagrams::Push> pushes;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    const std::string at = path + "[" + std::to_string(i) + "]";
    reader.RequireMap(item, at);
    reader.CheckKeys(item, at, {"start", "duration", "force", "direction"});
    for (const char* key : {"start", "duration", "force"}) {
      if (!item[key]) reader.Fail(at, item, std::string("missing key '") + key + "'");
    }
    diagrams::Push push;
    push.start = reader.Double(item["start"], at + ".start");
    if (push.start < 0 || push.start >= duration) {
      reader.Fail(at + ".start", item["start"],
                  "expected a time in [0, " + Number(duration) +
                      ") s (the scenario's duration), "
                      "found " +
                      item["start"].Scalar());
    }
    push.duration =
        reader.Range(item["duration"], at + ".duration", 0, kMaxPushDuration, "s", true);
    const YAML::Node force = item["force"];
    if (force.IsScalar()) {
      const double magnitude =
          reader.Range(force, at + ".force", 0, kMaxPushForce, "N (with a direction)");
      if (!item["direction"]) {
        reader.Fail(at, item,
                    "a force given as a number needs 'direction: forward|backward|left|right'");
      }
      push.force = magnitude * DirectionVector(reader, item["direction"], at + ".direction");
    } else if (force.IsSequence()) {
      if (force.size() != 3) {
        reader.Fail(at + ".force", force,
                    "expected a number or a list of 3 numbers (world x, y, z, N), found a list "
                    "of " +
                        std::to_string(force.size()));
      }
      if (item["direction"]) {
        reader.Fail(at + ".direction", item["direction"],
                    "a force given as a 3-vector has its own direction; remove 'direction'");
      }
      for (int k = 0; k < 3; ++k) {
        push.force[k] = reader.Double(force[k], at + ".force[" + std::to_string(k) + "]");
      }
      if (push.force.norm() > kMaxPushForce) {
        reader.Fail(at + ".force", force,
                    "expected a force of at most " + Number(kMaxPushForce) + " N, found " +
                        Number(push.force.norm()) + " N");
      }
    } else {
      reader.Fail(
          at + ".force", force,
          std::string("expected a number or a list of 3 numbers, found a ") + KindOf(force));
    }
    if (planar && push.force.y() != 0) {
      reader.Fail(at + ".force", force,
                  "the planar plant moves in the x-z plane only: a lateral force (y = " +
                      Number(push.force.y()) + " N) would have no effect");
    }
    pushes.push_back(push);
  }
  return pushes;
}

plants::IntegratorKind ReadIntegrator(const Reader& reader, const YAML::Node& node,
                                      const std::string& path) {
  static const std::map<std::string, plants::IntegratorKind> kKinds = {
      {"semi_explicit_euler2", plants::IntegratorKind::kSemiExplicitEuler2},
      {"semi_explicit_euler", plants::IntegratorKind::kSemiExplicitEuler},
      {"runge_kutta3", plants::IntegratorKind::kRungeKutta3},
      {"runge_kutta_merson", plants::IntegratorKind::kRungeKuttaMerson},
      {"cpodes", plants::IntegratorKind::kCPodes},
      {"explicit_euler", plants::IntegratorKind::kExplicitEuler},
      {"runge_kutta4", plants::IntegratorKind::kRungeKutta4}};
  const std::string name = reader.String(node, path);
  const auto found = kKinds.find(name);
  if (found == kKinds.end()) {
    reader.Fail(path, node,
                "expected semi_explicit_euler2, semi_explicit_euler, runge_kutta3, "
                "runge_kutta_merson, cpodes, explicit_euler or runge_kutta4, found \"" +
                    name + "\"");
  }
  return found->second;
}

plants::PlantEngine ReadEngine(const Reader& reader, const YAML::Node& node,
                               const std::string& path) {
  const std::string name = reader.String(node, path);
  if (name == "simbody") return plants::PlantEngine::kSimbody;
  if (name == "joint_space") return plants::PlantEngine::kJointSpace;
  reader.Fail(path, node, "expected simbody or joint_space, found \"" + name + "\"");
}

void ReadControllerGains(const Reader& reader, const YAML::Node& map, Scenario* scenario) {
  const std::string path = "controller";
  reader.RequireMap(map, path);
  reader.CheckKeys(map, path,
                   {"speed_regulation_gain", "max_speedup", "max_slowdown", "foot_placement_gain",
                    "foot_placement_max_offset", "step_foot_placement_gain", "swing_extension_rate",
                    "swing_retraction_rate", "swing_retraction_max", "lateral_velocity_gain",
                    "lateral_max_offset", "roll_kp", "roll_kd"});
  // Each key optional; the field keeps its default when the key is absent.
  const auto read = [&](const char* key, double lo, double hi, const char* unit, auto& field) {
    if (map[key]) field = reader.Range(map[key], path + "." + key, lo, hi, unit);
  };
  read("speed_regulation_gain", 0, 5, "", scenario->speed_regulation_gain);
  read("max_speedup", 0.01, 5, "m/s per step", scenario->max_speedup);
  read("max_slowdown", 0.01, 5, "m/s per step", scenario->max_slowdown);
  read("foot_placement_gain", 0, 5, "rad/(m/s)", scenario->foot_placement_gain);
  read("foot_placement_max_offset", 0, 0.6, "rad", scenario->foot_placement_max_offset);
  read("swing_extension_rate", 0, 20, "rad/s", scenario->swing_extension_rate);
  read("swing_retraction_rate", 0, 20, "rad/s", scenario->swing_retraction_rate);
  read("swing_retraction_max", 0, 1, "rad", scenario->swing_retraction_max);
  read("lateral_velocity_gain", 0, 2, "m/(m/s)", scenario->lateral_velocity_gain);
  read("lateral_max_offset", 0, 0.5, "m", scenario->lateral_max_offset);
  read("roll_kp", 0, 5000, "N m/rad", scenario->roll_kp);
  read("roll_kd", 0, 500, "N m s/rad", scenario->roll_kd);
  read("step_foot_placement_gain", 0, 5, "rad/(m/s)", scenario->step_foot_placement_gain);
}

// Degrees and degrees per second, as the gait specs' perturbations.
gait::StatePerturbation ReadInitialPerturbation(const Reader& reader, const YAML::Node& map) {
  const std::string path = "initial_perturbation";
  reader.RequireMap(map, path);
  reader.CheckKeys(map, path, {"d_theta", "d_theta_rate", "d_stance_leg_rate", "d_swing_leg_rate"});
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const auto read = [&](const char* key, double limit, const char* unit) {
    return map[key] ? kDeg * reader.Range(map[key], path + "." + key, -limit, limit, unit) : 0.0;
  };
  gait::StatePerturbation p;
  p.d_theta = read("d_theta", 30, "deg");
  p.d_theta_rate = read("d_theta_rate", 300, "deg/s");
  p.d_stance_leg_rate = read("d_stance_leg_rate", 300, "deg/s");
  p.d_swing_leg_rate = read("d_swing_leg_rate", 300, "deg/s");
  return p;
}

void ReadPlantOptions(const Reader& reader, const YAML::Node& map,
                      plants::MarloPlantOptions* options) {
  const std::string path = "plant_options";
  reader.RequireMap(map, path);
  reader.CheckKeys(map, path,
                   {"period", "friction", "stiffness", "dissipation", "transition_velocity",
                    "spin_friction", "integrator", "accuracy", "engine"});
  const auto at = [&](const char* key) { return path + "." + key; };
  // The ranges are MarloPlantOptions::Validate's, so the message can name the key.
  if (map["period"]) options->period = reader.Range(map["period"], at("period"), 1e-4, 2e-3, "s");
  if (map["friction"])
    options->contact.friction = reader.Range(map["friction"], at("friction"), 0, 5, "");
  if (map["stiffness"]) {
    options->contact.stiffness =
        reader.Range(map["stiffness"], at("stiffness"), 0, 1e12, "N/m^1.5", true);
  }
  if (map["dissipation"]) {
    options->contact.dissipation =
        reader.Range(map["dissipation"], at("dissipation"), 0, 1e3, "s/m");
  }
  if (map["transition_velocity"]) {
    options->contact.transition_velocity =
        reader.Range(map["transition_velocity"], at("transition_velocity"), 0, 10, "m/s", true);
  }
  if (map["spin_friction"]) {
    const std::string value = reader.String(map["spin_friction"], at("spin_friction"));
    if (value != "true" && value != "false") {
      reader.Fail(at("spin_friction"), map["spin_friction"],
                  "expected true or false, found \"" + value + "\"");
    }
    options->contact.spin_friction = value == "true";
  }
  if (map["integrator"])
    options->integrator = ReadIntegrator(reader, map["integrator"], at("integrator"));
  if (map["engine"]) options->engine = ReadEngine(reader, map["engine"], at("engine"));
  // Each engine has its own integrators (MarloPlantOptions::Validate).
  const bool fixed_step = options->integrator == plants::IntegratorKind::kSemiExplicitEuler ||
                          options->integrator == plants::IntegratorKind::kRungeKutta4;
  if (options->engine == plants::PlantEngine::kJointSpace && !fixed_step) {
    reader.Fail(at(map["integrator"] ? "integrator" : "engine"),
                map["integrator"] ? map["integrator"] : map["engine"],
                "the joint_space engine (the default) integrates with semi_explicit_euler or "
                "runge_kutta4; Simbody's error-controlled integrators need engine: simbody");
  }
  if (options->engine == plants::PlantEngine::kSimbody &&
      options->integrator == plants::IntegratorKind::kRungeKutta4) {
    reader.Fail(at("integrator"), map["integrator"],
                "runge_kutta4 is the joint_space engine's; engine: simbody has the others");
  }
  if (map["accuracy"])
    options->accuracy = reader.Range(map["accuracy"], at("accuracy"), 0, 0.1, "", true);
}

}  // namespace

fs::path DefaultModelsDir() { return plants::ShippedModelsFolder(); }

Scenario LoadScenario(const fs::path& file) { return LoadScenario(file, DefaultModelsDir()); }

Scenario LoadScenario(const fs::path& file, const fs::path& models_dir) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(file.string() + ": cannot open the scenario file");
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(file.string() + ": cannot read the scenario file");
  Scenario scenario =
      ParseScenario(text.str(), file.string(),
                    file.has_parent_path() ? file.parent_path() : fs::path("."), models_dir);
  scenario.file = file;
  scenario.name = file.stem().string();
  return scenario;
}

Scenario ParseScenario(const std::string& yaml_text, const std::string& source_name,
                       const fs::path& base_dir, const fs::path& models_dir) {
  const Reader reader(source_name);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(source_name + " (line " + std::to_string(e.mark.line + 1) +
                        "): YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) {
    throw ScenarioError(source_name + ": expected a mapping of scenario keys, found a " +
                        KindOf(root));
  }
  reader.CheckKeys(
      root, "",
      {"description", "plant", "duration", "terrain", "terrain_file", "speed_profile", "speed",
       "pushes", "policy", "fallback_policy", "urdf", "plant_options", "log_period",
       "initial_speed", "initial_perturbation", "initial_gait_speed", "seed", "controller"});

  Scenario scenario;
  if (root["description"]) scenario.description = reader.String(root["description"], "description");
  if (root["plant"]) {
    const std::string plant = reader.String(root["plant"], "plant");
    if (plant != "planar" && plant != "3d")
      reader.Fail("plant", root["plant"], "expected planar or 3d, found \"" + plant + "\"");
    scenario.planar = plant == "planar";
  }
  scenario.plant_options.planar = scenario.planar;
  if (root["duration"]) {
    scenario.duration =
        reader.Range(root["duration"], "duration", 0, kMaxScenarioDuration, "s", true);
  }

  if (root["terrain"] && root["terrain_file"]) {
    reader.Fail("terrain_file", root["terrain_file"],
                "give either 'terrain' or 'terrain_file', not both");
  }
  try {
    if (root["terrain"]) {
      scenario.terrain = plants::TerrainFromYamlNode(root["terrain"], source_name, "terrain");
    } else if (root["terrain_file"]) {
      scenario.terrain = plants::Terrain::FromYamlFile(
          ResolveFile(reader, root["terrain_file"], "terrain_file", base_dir, models_dir));
    }
  } catch (const plants::TerrainError& e) {
    throw ScenarioError(e.what());
  }

  if (root["speed_profile"] && root["speed"]) {
    reader.Fail("speed", root["speed"], "give either 'speed' or 'speed_profile', not both");
  }
  if (root["speed_profile"]) {
    scenario.speed_profile = ReadSpeedProfile(reader, root["speed_profile"]);
  } else if (root["speed"]) {
    scenario.speed_profile = {
        {0.0, reader.Range(root["speed"], "speed", -kMaxScenarioSpeed, kMaxScenarioSpeed, "m/s")}};
  }
  for (std::size_t i = 0; i < scenario.speed_profile.size(); ++i) {
    if (scenario.speed_profile[i].start >= scenario.duration) {
      const std::string at = "speed_profile[" + std::to_string(i) + "].start";
      reader.Fail(at, root["speed_profile"][i]["start"],
                  "expected a start before the scenario's duration (" + Number(scenario.duration) +
                      " s), found " + Number(scenario.speed_profile[i].start));
    }
  }

  if (root["pushes"]) {
    scenario.pushes = ReadPushes(reader, root["pushes"], scenario.duration, scenario.planar);
  }

  scenario.policy =
      root["policy"]
          ? ResolveFile(reader, root["policy"], "policy", base_dir, models_dir)
          : DefaultFile(reader, models_dir, fs::path("gaits") / "train_periodic.jsonl", "policy");
  if (root["fallback_policy"]) {
    scenario.fallback_policy =
        ResolveFile(reader, root["fallback_policy"], "fallback_policy", base_dir, models_dir);
  }
  scenario.urdf = root["urdf"]
                      ? ResolveFile(reader, root["urdf"], "urdf", base_dir, models_dir)
                      : DefaultFile(reader, models_dir, fs::path("marlo") / "marlo.urdf", "urdf");

  if (root["plant_options"])
    ReadPlantOptions(reader, root["plant_options"], &scenario.plant_options);
  if (root["log_period"]) {
    scenario.log_period = reader.Range(root["log_period"], "log_period", 1e-4, 1.0, "s");
  }
  if (root["initial_speed"]) {
    scenario.initial_speed = reader.Range(root["initial_speed"], "initial_speed",
                                          -kMaxScenarioSpeed, kMaxScenarioSpeed, "m/s");
  }
  if (root["initial_gait_speed"]) {
    scenario.initial_gait_speed = reader.Range(root["initial_gait_speed"], "initial_gait_speed",
                                               -kMaxScenarioSpeed, kMaxScenarioSpeed, "m/s");
  }
  if (root["initial_perturbation"]) {
    scenario.initial_perturbation = ReadInitialPerturbation(reader, root["initial_perturbation"]);
  }
  if (root["controller"]) ReadControllerGains(reader, root["controller"], &scenario);
  if (root["seed"]) {
    const YAML::Node node = root["seed"];
    long long seed = 0;
    try {
      reader.String(node, "seed");  // a scalar, or a message naming the key
      seed = node.as<long long>();
    } catch (const YAML::Exception&) {
      reader.Fail("seed", node, "expected an integer >= 0, found \"" + node.Scalar() + "\"");
    }
    if (seed < 0) reader.Fail("seed", node, "expected an integer >= 0, found " + node.Scalar());
    scenario.seed = static_cast<std::uint64_t>(seed);
  }

  try {
    scenario.plant_options.Validate();
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(source_name + ": plant_options: " + e.what());
  }
  return scenario;
}

diagrams::WalkingSimulationConfig ToWalkingSimulationConfig(const Scenario& scenario) {
  diagrams::WalkingSimulationConfig config;
  config.controller.urdf = scenario.urdf;
  config.controller.policy = scenario.policy;
  config.controller.fallback_policy = scenario.fallback_policy;
  config.controller.planar = scenario.planar;
  config.controller.speed_regulation_gain = scenario.speed_regulation_gain;
  config.controller.max_speedup = scenario.max_speedup;
  config.controller.max_slowdown = scenario.max_slowdown;
  config.initial_perturbation = scenario.initial_perturbation;
  // A run started on a named gait tells the estimator that speed: the first
  // step's policy features are those of a walk at it, as in the transition
  // gaits (otherwise the command stands in for it, as on the robot).
  config.initial_gait_speed = scenario.initial_gait_speed;
  config.controller.initial_step_speed = scenario.initial_gait_speed;
  config.controller.foot_placement_gain = scenario.foot_placement_gain;
  config.controller.foot_placement_max_offset = scenario.foot_placement_max_offset;
  config.controller.step_foot_placement_gain = scenario.step_foot_placement_gain;
  config.controller.swing_extension_rate = scenario.swing_extension_rate;
  config.controller.swing_retraction_rate = scenario.swing_retraction_rate;
  config.controller.swing_retraction_max = scenario.swing_retraction_max;
  config.controller.lateral.k_velocity = scenario.lateral_velocity_gain;
  config.controller.lateral.max_offset = scenario.lateral_max_offset;
  config.controller.lateral.kp_roll = scenario.roll_kp;
  config.controller.lateral.kd_roll = scenario.roll_kd;
  config.plant = scenario.plant_options;
  config.plant.planar = scenario.planar;
  config.terrain = scenario.terrain;
  config.speed_profile = scenario.speed_profile;
  config.pushes = scenario.pushes;
  config.log_period = scenario.log_period;
  return config;
}

double CommandedSpeedAt(const std::vector<diagrams::SpeedSegment>& profile, double t) {
  double speed = profile.empty() ? 0.0 : profile.front().speed;
  for (const diagrams::SpeedSegment& segment : profile) {
    if (t >= segment.start) speed = segment.speed;
  }
  return speed;
}

}  // namespace marlo::sim
