#pragma once
// The controller part of a scenario file (apps/marlo_sim/scenario.h has the
// whole schema, docs/simulation.md): the robot model, the policy, the speed
// profile and the controller's gains; what the robot's program reads. No
// simulation code: the plant, terrain and pushes are the full Scenario's
// (marlo_sim_core), which extends this one.
//
// Every error is a ScenarioError whose message starts with the file and
// names the key path and line (scenario_yaml.h).

#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "apps/marlo_sim/scenario_yaml.h"
#include "diagrams/speed_profile.h"
#include "diagrams/walking_controller.h"

namespace marlo::sim {

struct ControllerScenario {
  std::filesystem::path file;  // where it was read from (empty when parsed from text)
  std::string name;            // the file's stem
  std::string description;
  bool planar = true;                                             // plant: planar | 3d
  double duration = 20;                                           // s
  std::vector<diagrams::SpeedSegment> speed_profile{{0.0, 0.0}};  // starts at 0, increasing
  std::filesystem::path policy;                                   // resolved, existing
  std::filesystem::path fallback_policy;                          // resolved, existing; empty: none
  std::filesystem::path urdf;                                     // resolved, existing
  double log_period = 1e-3;                                       // s
  // The periodic gait the run starts on (m/s); NaN: the first commanded speed's.
  double initial_gait_speed = std::numeric_limits<double>::quiet_NaN();
  // The controller's speed feedbacks (key `controller`; WalkingControllerConfig).
  double speed_regulation_gain = 1.0;
  double max_speedup = 0.25;               // m/s per step
  double max_slowdown = 0.5;               // m/s per step
  double foot_placement_gain = 0.6;        // rad per m/s, within the step
  double foot_placement_max_offset = 0.3;  // rad
  double step_foot_placement_gain = 0.0;   // rad per m/s, step to step
  double swing_extension_rate = 4.0;       // rad/s of swing knee past T
  double swing_retraction_rate = 2.0;      // rad/s of swing leg past T
  double swing_retraction_max = 0.2;       // rad, the retraction's bound
  double heading_gain = 0.5;               // rad/rad, 3D heading feedback (0: the paper's, none)
  double heading_max_offset = 0.1;         // rad
  double heading_speed_gate = 0.5;         // m/s
  // The 3D robot's lateral foot placement (LateralFootPlacementConfig).
  double lateral_velocity_gain = 0.25;  // m of foot offset per m/s
  double lateral_max_offset = 0.15;     // m
  double roll_kp = 400.0;               // N m/rad, joint side
  double roll_kd = 40.0;                // N m s/rad
};

// Limits the reader enforces.
inline constexpr double kMaxScenarioDuration = 3600;                        // s
inline constexpr double kMaxScenarioSpeed = 2.0;                            // m/s, |speed|
inline constexpr std::size_t kMaxScenarioFileBytes = std::size_t{1} << 20;  // a scenario file

// The repository's models/ folder, where relative `policy`, `urdf` and
// `terrain_file` paths are looked up when not found next to the scenario.
// MARLO_MODELS_DIR in the environment overrides the compiled-in default.
std::filesystem::path DefaultModelsDir();

// Every top-level key of a scenario file (the controller's and the plant's).
const std::set<std::string>& ScenarioKeys();

// Reads the controller keys of the scenario mapping `root` into `scenario`
// (the other keys are checked to be scenario keys, and left to the caller).
void ReadControllerScenario(const ScenarioReader& reader, const YAML::Node& root,
                            const std::filesystem::path& base_dir,
                            const std::filesystem::path& models_dir, ControllerScenario* scenario);

// Reads a scenario file's controller part. Throws ScenarioError.
ControllerScenario LoadControllerScenario(const std::filesystem::path& file,
                                          const std::filesystem::path& models_dir);
// The YAML text as a mapping, or a ScenarioError naming `source_name`.
YAML::Node ParseScenarioYaml(const std::string& yaml_text, const std::string& source_name);
// The file's text, or a ScenarioError naming it.
std::string ReadScenarioText(const std::filesystem::path& file);

// The walking controller the scenario describes (1 kHz, planar or 3D like
// the plant).
diagrams::WalkingControllerConfig ToWalkingControllerConfig(const ControllerScenario& scenario);

}  // namespace marlo::sim
