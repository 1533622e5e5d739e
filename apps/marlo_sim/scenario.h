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
// The controller part (policy, speed profile, gains) is ControllerScenario
// (controller_scenario.h, no simulation code), which the robot's program
// reads on its own.

#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/marlo_sim/controller_scenario.h"
#include "diagrams/walking_simulation.h"
#include "plants/simbody/marlo_plant_options.h"
#include "plants/terrain/terrain.h"

namespace marlo::sim {

struct Scenario : ControllerScenario {
  plants::Terrain terrain = plants::Terrain::Flat();
  std::vector<diagrams::Push> pushes;
  plants::MarloPlantOptions plant_options;       // .planar follows `plant`
  double initial_speed = 0;                      // m/s, forward speed of the initial state
  gait::StatePerturbation initial_perturbation;  // of the initial state (rad, rad/s)
  std::uint64_t seed = 0;                        // for anything random in a run (none yet)
};

// Limits the reader enforces (beyond the plant's own, which it mirrors, and
// controller_scenario.h's).
inline constexpr double kMaxPushForce = 2000;   // N, |force|
inline constexpr double kMaxPushDuration = 10;  // s
// plant_options.stiffness x period^2 (N s^2/m^1.5) the fixed-step integrators
// (semi_explicit_euler, runge_kutta4; their step is one period) step stably:
// measured on planar_walk_0.4 (3 s), both stable at 100 / period^2 for periods
// of 0.1, 0.5, 1 and 2 ms, and the first divergence found 5 times above it
// (semi_explicit_euler at 1 ms: 9e8 falls, 8e8 walks; docs/simulation.md).
inline constexpr double kMaxFixedStepStiffnessTimesPeriodSquared = 100;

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
using diagrams::CommandedSpeedAt;

}  // namespace marlo::sim
