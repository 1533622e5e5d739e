#include "systems/estimators/terrain_estimator.h"

#include <cmath>
#include <stdexcept>

namespace marlo::systems {

TerrainEstimator::TerrainEstimator(const TerrainEstimatorConfig& config, std::string name)
    : LeafSystem(std::move(name)), config_(config) {
  if (!(config.smoothing > 0 && config.smoothing <= 1)) {
    throw std::invalid_argument("TerrainEstimator '" + get_name() +
                                "': smoothing must be in (0, 1], got " +
                                std::to_string(config.smoothing));
  }
  DeclareAbstractInputPort<ControlState>("control_state");
  DeclareAbstractState(TerrainEstimate{});
  DeclareAbstractOutputPort<TerrainEstimate>(
      "terrain", TerrainEstimate{},
      [](const Context& context, TerrainEstimate* out) {
        *out = context.get_abstract_state<TerrainEstimate>(0);
      },
      DirectFeedthrough::None());
  DeclarePeriodicUnrestrictedUpdateEvent(config.period, 0, Bind(&TerrainEstimator::Update));
}

void TerrainEstimator::Update(const Context& context, State* next) const {
  const ControlState& s = get_input_port(0).Eval<ControlState>(context);
  const TerrainEstimate& old = context.get_abstract_state<TerrainEstimate>(0);
  if (!s.valid || s.step_index == old.step_index || s.step_index == 0) return;
  TerrainEstimate estimate = old;
  const double a = old.step_index < 0 ? 1.0 : config_.smoothing;
  estimate.step_height = (1 - a) * old.step_height + a * s.last_step.y();
  if (std::abs(s.last_step.x()) >= config_.min_step_length) {
    const double slope =
        std::atan2(s.last_step.y() * (s.last_step.x() >= 0 ? 1 : -1), std::abs(s.last_step.x()));
    estimate.slope = (1 - a) * old.slope + a * slope;
  }
  estimate.step_index = s.step_index;
  next->get_mutable_abstract_state<TerrainEstimate>(0) = estimate;
}

}  // namespace marlo::systems
