#include "apps/marlo_sim/controller_scenario.h"

#include "plants/model/models_folder.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace marlo::sim {
namespace {

namespace fs = std::filesystem;

std::vector<diagrams::SpeedSegment> ReadSpeedProfile(const ScenarioReader& reader,
                                                     const YAML::Node& list) {
  const std::string path = "speed_profile";
  if (!list.IsSequence() || list.size() == 0) {
    reader.Fail(path, list,
                std::string("expected a non-empty list of {start, speed}, found a ") +
                    (list.IsSequence() ? "empty list" : YamlKindOf(list)));
  }
  std::vector<diagrams::SpeedSegment> profile;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    const std::string at = path + "[" + std::to_string(i) + "]";
    reader.RequireMap(item, at);
    reader.CheckKeys(item, at, {"start", "speed", "heading_deg"});
    for (const char* key : {"start", "speed"}) {
      if (!item[key]) reader.Fail(at, item, std::string("missing key '") + key + "'");
    }
    diagrams::SpeedSegment segment;
    segment.start = reader.Range(item["start"], at + ".start", 0, kMaxScenarioDuration, "s");
    segment.speed =
        reader.Range(item["speed"], at + ".speed", -kMaxScenarioSpeed, kMaxScenarioSpeed, "m/s");
    if (item["heading_deg"]) {
      segment.heading =
          reader.Range(item["heading_deg"], at + ".heading_deg", -3600, 3600, "deg") * M_PI / 180;
    }
    if (i == 0 && segment.start != 0) {
      reader.Fail(at + ".start", item["start"],
                  "the profile must start at 0 s, found " + item["start"].Scalar());
    }
    if (i > 0 && !(segment.start > profile.back().start)) {
      reader.Fail(at + ".start", item["start"],
                  "expected a start after the previous segment's " +
                      ScenarioNumber(profile.back().start) + " s, found " + item["start"].Scalar());
    }
    profile.push_back(segment);
  }
  return profile;
}

void ReadControllerGains(const ScenarioReader& reader, const YAML::Node& map,
                         ControllerScenario* scenario) {
  const std::string path = "controller";
  reader.RequireMap(map, path);
  reader.CheckKeys(map, path,
                   {"speed_regulation_gain", "max_speedup", "max_slowdown", "foot_placement_gain",
                    "foot_placement_max_offset", "step_foot_placement_gain", "swing_extension_rate",
                    "swing_retraction_rate", "swing_retraction_max", "lateral_velocity_gain",
                    "lateral_max_offset", "roll_kp", "roll_kd", "heading_gain",
                    "heading_max_offset", "heading_speed_gate"});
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
  read("heading_gain", 0, 5, "rad/rad", scenario->heading_gain);
  read("heading_max_offset", 0, 0.5, "rad", scenario->heading_max_offset);
  read("heading_speed_gate", 0.01, 1e9, "m/s", scenario->heading_speed_gate);
}

}  // namespace

fs::path DefaultModelsDir() { return plants::ShippedModelsFolder(); }

const std::set<std::string>& ScenarioKeys() {
  static const std::set<std::string> keys = {"description",
                                             "plant",
                                             "duration",
                                             "terrain",
                                             "terrain_file",
                                             "speed_profile",
                                             "speed",
                                             "pushes",
                                             "policy",
                                             "fallback_policy",
                                             "urdf",
                                             "plant_options",
                                             "log_period",
                                             "initial_speed",
                                             "initial_perturbation",
                                             "initial_gait_speed",
                                             "seed",
                                             "controller"};
  return keys;
}

std::string ReadScenarioText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(file.string() + ": cannot open the scenario file");
  // Bounded, so a device or a huge file (--scenario /dev/zero) is refused, not read forever.
  std::string text(kMaxScenarioFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ScenarioError(file.string() + ": cannot read the scenario file");
  if (static_cast<std::size_t>(in.gcount()) > kMaxScenarioFileBytes) {
    throw ScenarioError(file.string() + ": larger than " +
                        std::to_string(kMaxScenarioFileBytes >> 20) +
                        " MiB; a scenario is a short YAML file");
  }
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

YAML::Node ParseScenarioYaml(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(source_name + " (line " + std::to_string(e.mark.line + 1) +
                        "): YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) {
    throw ScenarioError(source_name + ": expected a mapping of scenario keys, found a " +
                        YamlKindOf(root));
  }
  return root;
}

void ReadControllerScenario(const ScenarioReader& reader, const YAML::Node& root,
                            const fs::path& base_dir, const fs::path& models_dir,
                            ControllerScenario* scenario) {
  reader.CheckKeys(root, "", ScenarioKeys());
  if (root["description"]) {
    scenario->description = reader.String(root["description"], "description");
  }
  if (root["plant"]) {
    const std::string plant = reader.String(root["plant"], "plant");
    if (plant != "planar" && plant != "3d")
      reader.Fail("plant", root["plant"], "expected planar or 3d, found \"" + plant + "\"");
    scenario->planar = plant == "planar";
  }
  if (root["duration"]) {
    scenario->duration =
        reader.Range(root["duration"], "duration", 0, kMaxScenarioDuration, "s", true);
  }
  if (root["speed_profile"] && root["speed"]) {
    reader.Fail("speed", root["speed"], "give either 'speed' or 'speed_profile', not both");
  }
  if (root["speed_profile"]) {
    scenario->speed_profile = ReadSpeedProfile(reader, root["speed_profile"]);
  } else if (root["speed"]) {
    scenario->speed_profile = {
        {0.0, reader.Range(root["speed"], "speed", -kMaxScenarioSpeed, kMaxScenarioSpeed, "m/s")}};
  }
  for (std::size_t i = 0; i < scenario->speed_profile.size(); ++i) {
    if (scenario->speed_profile[i].start >= scenario->duration) {
      const std::string at = "speed_profile[" + std::to_string(i) + "].start";
      reader.Fail(at, root["speed_profile"][i]["start"],
                  "expected a start before the scenario's duration (" +
                      ScenarioNumber(scenario->duration) + " s), found " +
                      ScenarioNumber(scenario->speed_profile[i].start));
    }
  }
  scenario->policy =
      root["policy"]
          ? reader.ResolveFile(root["policy"], "policy", base_dir, models_dir)
          : reader.DefaultFile(models_dir, fs::path("gaits") / "train_periodic.jsonl", "policy");
  if (root["fallback_policy"]) {
    scenario->fallback_policy =
        reader.ResolveFile(root["fallback_policy"], "fallback_policy", base_dir, models_dir);
  }
  scenario->urdf = root["urdf"]
                       ? reader.ResolveFile(root["urdf"], "urdf", base_dir, models_dir)
                       : reader.DefaultFile(models_dir, fs::path("marlo") / "marlo.urdf", "urdf");
  if (root["log_period"]) {
    scenario->log_period = reader.Range(root["log_period"], "log_period", 1e-4, 1.0, "s");
  }
  if (root["initial_gait_speed"]) {
    scenario->initial_gait_speed = reader.Range(root["initial_gait_speed"], "initial_gait_speed",
                                                -kMaxScenarioSpeed, kMaxScenarioSpeed, "m/s");
  }
  if (root["controller"]) ReadControllerGains(reader, root["controller"], scenario);
}

ControllerScenario LoadControllerScenario(const fs::path& file, const fs::path& models_dir) {
  const ScenarioReader reader(file.string());
  const YAML::Node root = ParseScenarioYaml(ReadScenarioText(file), file.string());
  ControllerScenario scenario;
  ReadControllerScenario(reader, root, file.has_parent_path() ? file.parent_path() : fs::path("."),
                         models_dir, &scenario);
  scenario.file = file;
  scenario.name = file.stem().string();
  return scenario;
}

diagrams::WalkingControllerConfig ToWalkingControllerConfig(const ControllerScenario& scenario) {
  diagrams::WalkingControllerConfig config;
  config.urdf = scenario.urdf;
  config.policy = scenario.policy;
  config.fallback_policy = scenario.fallback_policy;
  config.planar = scenario.planar;
  config.speed_regulation_gain = scenario.speed_regulation_gain;
  config.max_speedup = scenario.max_speedup;
  config.max_slowdown = scenario.max_slowdown;
  // A run started on a named gait tells the estimator that speed: the first
  // step's policy features are those of a walk at it, as in the transition
  // gaits (otherwise the command stands in for it, as on the robot).
  config.initial_step_speed = scenario.initial_gait_speed;
  config.foot_placement_gain = scenario.foot_placement_gain;
  config.foot_placement_max_offset = scenario.foot_placement_max_offset;
  config.heading_gain = scenario.heading_gain;
  config.heading_max_offset = scenario.heading_max_offset;
  config.heading_speed_gate = scenario.heading_speed_gate;
  config.step_foot_placement_gain = scenario.step_foot_placement_gain;
  config.swing_extension_rate = scenario.swing_extension_rate;
  config.swing_retraction_rate = scenario.swing_retraction_rate;
  config.swing_retraction_max = scenario.swing_retraction_max;
  config.lateral.k_velocity = scenario.lateral_velocity_gain;
  config.lateral.max_offset = scenario.lateral_max_offset;
  config.lateral.kp_roll = scenario.roll_kp;
  config.lateral.kd_roll = scenario.roll_kd;
  return config;
}

}  // namespace marlo::sim
