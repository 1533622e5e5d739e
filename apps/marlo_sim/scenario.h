#pragma once
// A simulation scenario: what `marlo-sim` runs, read from a YAML file
// (docs/simulation.md has the schema). A Scenario is plain data; it becomes a
// diagrams::WalkingSimulationConfig with ToWalkingSimulationConfig.
//
//   plant: planar                 # planar | 3d
//   duration: 20                  # s
//   terrain: {type: slope, angle_deg: 10, start: 1}   # or terrain_file: PATH
//   speed_profile:                # or speed: 0.8
//     - {start: 0, speed: 0}
//     - {start: 5, speed: 1.0}
//   pushes:
//     - {start: 6, duration: 0.35, force: 200, direction: forward}
//   policy: gaits/train_periodic.jsonl
//   fallback_policy: policies/speed_li.json   # optional (systems/policy/gait_policy.h)
//   plant_options: {period: 0.001, friction: 0.6, integrator: semi_explicit_euler2}
//
// Every error (unknown key, wrong type, value out of range, missing file,
// YAML syntax) is a ScenarioError whose message starts with the file and
// names the key path and line, e.g.
//   "models/scenarios/x.yaml: pushes[1].duration (line 12): expected a
//    number in (0, 10] s, found -1".

#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "diagrams/walking_simulation.h"
#include "plants/simbody/marlo_plant_options.h"
#include "plants/terrain/terrain.h"

namespace marlo::sim {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Scenario {
  std::filesystem::path file;  // where it was read from (empty when parsed from text)
  std::string name;            // the file's stem
  std::string description;
  bool planar = true;    // plant: planar | 3d
  double duration = 20;  // s
  plants::Terrain terrain = plants::Terrain::Flat();
  std::vector<diagrams::SpeedSegment> speed_profile{{0.0, 0.0}};  // starts at 0, increasing
  std::vector<diagrams::Push> pushes;
  std::filesystem::path policy;                  // resolved, existing
  std::filesystem::path fallback_policy;         // resolved, existing; empty: none
  std::filesystem::path urdf;                    // resolved, existing
  plants::MarloPlantOptions plant_options;       // .planar follows `plant`
  double log_period = 1e-3;                      // s
  double initial_speed = 0;                      // m/s, forward speed of the initial state
  gait::StatePerturbation initial_perturbation;  // of the initial state (rad, rad/s)
  // The periodic gait the run starts on (m/s); NaN: the first commanded speed's.
  double initial_gait_speed = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t seed = 0;  // for anything random in a run (none yet)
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
  // The 3D robot's lateral foot placement (LateralFootPlacementConfig).
  double lateral_velocity_gain = 0.25;  // m of foot offset per m/s
  double lateral_max_offset = 0.15;     // m
  double roll_kp = 400.0;               // N m/rad, joint side
  double roll_kd = 40.0;                // N m s/rad
};

// Limits the reader enforces (beyond the plant's own, which it mirrors).
inline constexpr double kMaxScenarioDuration = 3600;  // s
inline constexpr double kMaxScenarioSpeed = 2.0;      // m/s, |speed|
inline constexpr double kMaxPushForce = 2000;         // N, |force|
inline constexpr double kMaxPushDuration = 10;        // s
inline constexpr std::size_t kMaxScenarioFileBytes = std::size_t{1} << 20;
// plant_options.stiffness x period^2 (N s^2/m^1.5) the fixed-step integrators
// (semi_explicit_euler, runge_kutta4; their step is one period) step stably:
// measured on planar_walk_0.4 (3 s), both stable at 100 / period^2 for periods
// of 0.1, 0.5, 1 and 2 ms, and the first divergence found 5 times above it
// (semi_explicit_euler at 1 ms: 9e8 falls, 8e8 walks; docs/simulation.md).
inline constexpr double kMaxFixedStepStiffnessTimesPeriodSquared = 100;

// The repository's models/ folder, where relative `policy`, `urdf` and
// `terrain_file` paths are looked up when not found next to the scenario.
// MARLO_MODELS_DIR in the environment overrides the compiled-in default.
std::filesystem::path DefaultModelsDir();

// Reads and checks a scenario file. Throws ScenarioError.
Scenario LoadScenario(const std::filesystem::path& file);
Scenario LoadScenario(const std::filesystem::path& file, const std::filesystem::path& models_dir);

// The same from text: `source_name` starts messages, relative paths are
// looked up in `base_dir` and then in `models_dir`.
Scenario ParseScenario(const std::string& yaml_text, const std::string& source_name,
                       const std::filesystem::path& base_dir,
                       const std::filesystem::path& models_dir);

// The walking-simulation configuration the scenario describes (controller
// at 1 kHz, planar or 3D like the plant).
diagrams::WalkingSimulationConfig ToWalkingSimulationConfig(const Scenario& scenario);

// The commanded speed at time t (the segment holding t).
double CommandedSpeedAt(const std::vector<diagrams::SpeedSegment>& profile, double t);

}  // namespace marlo::sim
