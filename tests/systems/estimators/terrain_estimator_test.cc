#include "systems/estimators/terrain_estimator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "systems/analysis/simulator.h"

namespace marlo::systems {
namespace {

TEST(TerrainEstimatorTest, StepHeightAndSlopeFromTheLastTouchdown) {
  TerrainEstimator estimator;
  Simulator simulator(estimator);
  ControlState s;
  s.valid = true;
  auto feed = [&](long step, double dx, double dz) {
    s.step_index = step;
    s.last_step = Eigen::Vector2d(dx, dz);
    estimator.get_input_port(0).FixValue(&simulator.get_mutable_context(), s);
    simulator.AdvanceTo(simulator.get_context().get_time() + 1e-3);
    return estimator.get_output_port(0).Eval<TerrainEstimate>(simulator.get_context());
  };
  EXPECT_EQ(feed(0, 0.3, 0.05).step_index, -1);  // no touchdown yet
  const TerrainEstimate e = feed(1, 0.3, 0.3 * std::tan(0.1));
  EXPECT_EQ(e.step_index, 1);
  EXPECT_NEAR(e.step_height, 0.3 * std::tan(0.1), 1e-12);
  EXPECT_NEAR(e.slope, 0.1, 1e-12);
  // Walking backwards down the same slope reads the same slope along +x.
  const TerrainEstimate back = feed(2, -0.3, -0.3 * std::tan(0.1));
  EXPECT_NEAR(back.slope, 0.1, 1e-12);
  TerrainEstimatorConfig bad;
  bad.smoothing = 0;
  EXPECT_THAT([&] { TerrainEstimator e2(bad); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("smoothing must be in (0, 1]")));
}

}  // namespace
}  // namespace marlo::systems
