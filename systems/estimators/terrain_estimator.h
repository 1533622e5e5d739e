#pragma once
// TerrainEstimator: the height and slope of the ground from the feet's
// relative position at each touchdown (the paper's double-support estimate;
// MARLO has no camera). Assumes the terrain ahead continues like the last
// step: the next footfall is expected `step_height` above the stance foot.
//
//                      +------------------+
//  control_state ----> | TerrainEstimator | ---> terrain (TerrainEstimate)
//                      +------------------+

#include "systems/estimators/control_state.h"
#include "systems/framework/leaf_system.h"

namespace marlo::systems {

struct TerrainEstimate {
  long step_index = -1;    // the step it was measured at (-1: none yet)
  double step_height = 0;  // m, last footfall relative to the previous stance foot
  double slope = 0;        // rad, of the ground along +x (rising forward positive)
};

struct TerrainEstimatorConfig {
  double period = 1e-3;
  // Exponential smoothing over steps: 1 = use the last step only.
  double smoothing = 1.0;
  double min_step_length = 0.05;  // m: below it the slope is not updated
};

class TerrainEstimator final : public LeafSystem {
 public:
  explicit TerrainEstimator(const TerrainEstimatorConfig& config = {},
                            std::string name = "terrain_estimator");

 private:
  void Update(const Context& context, State* next) const;
  TerrainEstimatorConfig config_;
};

}  // namespace marlo::systems
