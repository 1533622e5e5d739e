#pragma once
// The fall monitor: a systems::Monitor that stops a walking simulation as
// soon as the robot has fallen (FallCriteria in apps/marlo_sim/run_summary.h:
// the torso below 0.55 m above the terrain under it, or pitched or rolled
// beyond 60 deg). It reads the plant's ground_truth output (the simulator
// calls it after every step), not the controller's estimate: falling is a
// fact about the simulated robot, whatever the controller believes.

#include <memory>
#include <string>

#include "apps/marlo_sim/run_summary.h"
#include "plants/terrain/terrain.h"
#include "systems/analysis/simulator.h"
#include "systems/framework/diagram.h"

namespace marlo::sim {

// What the monitor saw; shared with whoever set it up.
struct FallRecord {
  bool fell = false;
  double time = -1;
  std::string reason;
};

// `plant` is the MarloPlant inside `diagram` (its ground_truth output is a
// plants::MarloGroundTruth). The monitor's stop reason starts with "fall: ".
systems::Monitor MakeFallMonitor(const systems::Diagram& diagram, const systems::System& plant,
                                 plants::Terrain terrain, FallCriteria criteria,
                                 std::shared_ptr<FallRecord> record);

}  // namespace marlo::sim
