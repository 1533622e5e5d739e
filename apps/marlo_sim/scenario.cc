#include "apps/marlo_sim/scenario.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>

#include "plants/model/models_folder.h"
#include "plants/terrain/terrain_yaml.h"

namespace marlo::sim {
namespace {

namespace fs = std::filesystem;
using Reader = ScenarioReader;

std::string Number(double value) { return ScenarioNumber(value); }
const char* KindOf(const YAML::Node& node) { return YamlKindOf(node); }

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
  // A fixed step (one period) steps a stiff contact only up to a limit; past
  // it the contact diverges and the run reports a fall that never happened.
  const double step_limit =
      kMaxFixedStepStiffnessTimesPeriodSquared / (options->period * options->period);
  if (fixed_step && options->contact.stiffness > step_limit * (1 + 1e-12)) {  // 1e8 at 1 ms passes
    const char* key = map["stiffness"] ? "stiffness" : "period";
    reader.Fail(
        at(key), map[key],
        "the fixed-step integrator " +
            std::string(options->integrator == plants::IntegratorKind::kRungeKutta4
                            ? "runge_kutta4"
                            : "semi_explicit_euler") +
            " steps a contact stiffness of at most " + Number(step_limit) + " N/m^1.5 at period " +
            Number(options->period) +
            " s (stiffness x period^2 <= " + Number(kMaxFixedStepStiffnessTimesPeriodSquared) +
            "; stiffer contact diverges), found stiffness " + Number(options->contact.stiffness));
  }
}

}  // namespace

Scenario LoadScenario(const fs::path& file) { return LoadScenario(file, DefaultModelsDir()); }

Scenario LoadScenario(const fs::path& file, const fs::path& models_dir) {
  Scenario scenario =
      ParseScenario(ReadScenarioText(file), file.string(),
                    file.has_parent_path() ? file.parent_path() : fs::path("."), models_dir);
  scenario.file = file;
  scenario.name = file.stem().string();
  return scenario;
}

Scenario ParseScenario(const std::string& yaml_text, const std::string& source_name,
                       const fs::path& base_dir, const fs::path& models_dir) {
  const Reader reader(source_name);
  const YAML::Node root = ParseScenarioYaml(yaml_text, source_name);
  Scenario scenario;
  ReadControllerScenario(reader, root, base_dir, models_dir, &scenario);
  scenario.plant_options.planar = scenario.planar;

  if (root["terrain"] && root["terrain_file"]) {
    reader.Fail("terrain_file", root["terrain_file"],
                "give either 'terrain' or 'terrain_file', not both");
  }
  try {
    if (root["terrain"]) {
      scenario.terrain = plants::TerrainFromYamlNode(root["terrain"], source_name, "terrain");
    } else if (root["terrain_file"]) {
      const fs::path terrain_file =
          reader.ResolveFile(root["terrain_file"], "terrain_file", base_dir, models_dir);
      try {
        scenario.terrain = plants::Terrain::FromYamlFile(terrain_file);
      } catch (const plants::TerrainError& e) {
        // The terrain file's own message, and the scenario key that led there.
        reader.Fail("terrain_file", root["terrain_file"], e.what());
      }
    }
  } catch (const plants::TerrainError& e) {
    throw ScenarioError(e.what());
  }

  if (root["pushes"]) {
    scenario.pushes = ReadPushes(reader, root["pushes"], scenario.duration, scenario.planar);
  }

  if (root["plant_options"])
    ReadPlantOptions(reader, root["plant_options"], &scenario.plant_options);
  if (root["initial_speed"]) {
    scenario.initial_speed = reader.Range(root["initial_speed"], "initial_speed",
                                          -kMaxScenarioSpeed, kMaxScenarioSpeed, "m/s");
  }
  if (root["initial_perturbation"]) {
    scenario.initial_perturbation = ReadInitialPerturbation(reader, root["initial_perturbation"]);
  }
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
  config.controller = ToWalkingControllerConfig(scenario);
  config.initial_perturbation = scenario.initial_perturbation;
  // The plant starts on the gait the controller is told of (controller_scenario.cc).
  config.initial_gait_speed = scenario.initial_gait_speed;
  config.plant = scenario.plant_options;
  config.plant.planar = scenario.planar;
  config.terrain = scenario.terrain;
  config.speed_profile = scenario.speed_profile;
  config.pushes = scenario.pushes;
  config.log_period = scenario.log_period;
  return config;
}

}  // namespace marlo::sim
