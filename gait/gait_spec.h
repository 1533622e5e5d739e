#pragma once
// Build specs for gait libraries (YAML; docs/gait-design.md) and the task
// lists they expand to.
//
// Periodic grid:
//   kind: periodic_grid
//   speed:          {min: -1.2, max: 1.2, step: 0.2}    # m/s
//   terrain_height: {min: -0.1, max: 0.1, step: 0.05}   # m
//   optimizer: {rk4_steps: 50, derivatives: forward, backoff: 0.01,
//               max_evaluations: 600}                    # optional
//
// Transitions (three-step optimizations between periodic gaits):
//   kind: transition
//   periodic_library: train_periodic.jsonl   # relative to the spec's folder
//   steps: 3
//   terrain_height: 0.0
//   pairs: [[0.0, 0.4], [0.4, 0.0]]          # (from, to) speeds in the library
//   perturbations:                           # optional; deg and deg/s
//     - {d_theta: -15, d_theta_rate: 0, d_stance_leg_rate: 0, d_swing_leg_rate: 0}
//   optimizer: {...}                         # optional, as above
//
// Every error names the spec file and the key, and says what was expected.

#include <filesystem>
#include <string>
#include <vector>

#include "gait/gait_optimizer.h"
#include "gait/spec_error.h"
#include "gait/state_perturbation.h"

namespace marlo::gait {

struct GridAxis {
  double min = 0, max = 0, step = 0;
  std::vector<double> Values() const;
};

struct GaitSpec {
  enum class Kind { kPeriodicGrid, kTransition };
  Kind kind = Kind::kPeriodicGrid;
  std::filesystem::path source;  // the YAML file
  // Periodic grid.
  GridAxis speed, terrain_height;
  // Transitions.
  std::filesystem::path periodic_library;  // resolved against the spec's folder
  std::string periodic_library_as_written;
  int steps = 3;
  double transition_height = 0;
  std::vector<std::pair<double, double>> pairs;
  std::vector<StatePerturbation> perturbations;  // the unperturbed start is always included
  OptimizerOptions optimizer;

  // Canonical JSON of everything that determines the library's content
  // (goes into the side-car; resume and merge compare it).
  std::string ToJson() const;
};

GaitSpec LoadGaitSpec(const std::filesystem::path& yaml_file);
GaitSpec ParseGaitSpec(const std::string& yaml_text, const std::filesystem::path& source);

// One optimization of a build.
struct GaitTask {
  int index = 0;   // position in the task list
  std::string id;  // record id (multi-step: the prefix; records add "/s<k>")
  GaitKind kind = GaitKind::kPeriodic;
  // Periodic.
  double speed = 0, terrain_height = 0;
  int speed_index = -1, height_index = -1;
  // Transition.
  int from_index = -1, to_index = -1;  // into the spec's pair speeds (speed index of the grid)
  double from_speed = 0, to_speed = 0;
  int perturbation_index = -1;
  StatePerturbation perturbation;
};

std::vector<GaitTask> ExpandTasks(const GaitSpec& spec);

// "periodic/v+0.200/h-0.050"
std::string PeriodicGaitId(double speed, double terrain_height);

}  // namespace marlo::gait
