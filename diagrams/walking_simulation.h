#pragma once
// A walking simulation: the MARLO plant (planar or 3D) on a terrain, the
// walking controller diagram, an operator command source (a speed profile),
// push disturbances on the torso, and log sinks.
//
//   speed profile --> command --+
//                               v
//        +-----------> [ WalkingController ] --motor_torque--> [ MarloPlant ] --+--> ground_truth
//        |                                                       ^    |         |
//        +-------------------------- sensors --------------------|----+         |
//                                                                |              |
//   [ PushDisturbance ] --external_force-------------------------+   log sinks <+

#include <filesystem>
#include <limits>
#include <memory>
#include <vector>

#include "diagrams/speed_profile.h"
#include "diagrams/walking_controller.h"
#include "diagrams/walking_log_vector.h"
#include "gait/state_perturbation.h"
#include "plants/simbody/marlo_plant.h"
#include "plants/simbody/marlo_plant_options.h"
#include "plants/terrain/terrain.h"
#include "systems/framework/diagram.h"
#include "systems/primitives/vector_log_sink.h"

namespace marlo::diagrams {

// A force on the torso's centre of mass: `force` (world frame, N) from
// `start` for `duration` seconds.
struct Push {
  double start = 0;
  double duration = 0;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
};

struct WalkingSimulationConfig {
  WalkingControllerConfig controller;
  plants::MarloPlantOptions plant;
  plants::Terrain terrain = plants::Terrain::Flat();
  std::vector<SpeedSegment> speed_profile;  // at least one segment
  std::vector<Push> pushes;
  double log_period = 1e-3;  // s
  // The gait library the initial state is taken from; empty: the
  // controller's policy when it is a gait library (.jsonl), else the shipped
  // models/gaits/train_periodic.jsonl next to the URDF's models folder.
  std::filesystem::path initial_state_library;
  // Added to the initial gait's post-impact state (a perturbed start, as the
  // perturbed transition gaits start: gait/state_perturbation.h).
  gait::StatePerturbation initial_perturbation;
  // The speed of the periodic gait the walk starts on; NaN: the first
  // commanded speed's. (Tell the controller too:
  // controller.initial_step_speed.)
  double initial_gait_speed = std::numeric_limits<double>::quiet_NaN();
};

struct WalkingSimulation {
  std::unique_ptr<systems::Diagram> diagram;
  const plants::MarloPlant* plant = nullptr;     // the MarloPlant block
  const systems::Diagram* controller = nullptr;  // the WalkingController diagram
  const systems::VectorLogSink* log = nullptr;   // columns: WalkingLogColumns()
  // Where the run starts: the post-impact state of the periodic gait nearest
  // the first commanded speed (on flat ground), right leg in stance.
  plants::MarloPose initial_pose;

  // A context of `diagram` with the plant at `initial_pose`: start from this.
  std::unique_ptr<systems::Context> CreateInitialContext() const;
};

WalkingSimulation MakeWalkingSimulation(const WalkingSimulationConfig& config);

// The pose a walk of `config` starts from (WalkingSimulation::initial_pose):
// shared with the robot emulator, which starts its plant where the
// simulation does. Throws naming the gait library when it has no gait.
plants::MarloPose InitialWalkingPose(const WalkingSimulationConfig& config);

}  // namespace marlo::diagrams
