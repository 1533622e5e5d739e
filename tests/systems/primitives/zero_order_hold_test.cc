#include "systems/primitives/zero_order_hold.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/analysis/simulator.h"
#include "systems/framework/diagram_builder.h"
#include "systems/primitives/piecewise_linear_source.h"

namespace marlo::systems {
namespace {

TEST(ZeroOrderHoldTest, SamplesAtItsPeriodAndHolds) {
  DiagramBuilder builder("zoh");
  auto* ramp = builder.AddSystem<PiecewiseLinearSource>(
      "ramp", std::vector<double>{0, 1},
      std::vector<Eigen::VectorXd>{Eigen::VectorXd::Constant(1, 0),
                                   Eigen::VectorXd::Constant(1, 1)});
  auto* hold = builder.AddSystem<ZeroOrderHold>("hold", 0.1, 1);
  builder.Connect(ramp->get_output_port(0), hold->get_input_port(0));
  builder.ExportOutput(hold->get_output_port(0), "y");
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(0.35);
  // Last sample at 0.3 s.
  EXPECT_NEAR(diagram->get_output_port(0).Eval(simulator.get_context())[0], 0.3, 1e-15);
  EXPECT_FALSE(hold->HasDirectFeedthrough(0, 0));
}

}  // namespace
}  // namespace marlo::systems
