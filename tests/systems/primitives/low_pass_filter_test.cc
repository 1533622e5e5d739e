#include "systems/primitives/low_pass_filter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "systems/analysis/runge_kutta4_integrator.h"
#include "systems/analysis/simulator.h"

namespace marlo::systems {
namespace {

TEST(LowPassFilterTest, StepResponseIsAnExponential) {
  LowPassFilter filter("filter", 0.25, 1);
  auto context = filter.CreateDefaultContext();
  filter.get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Constant(1, 2.0));
  filter.SetInitialOutput(context.get(), Eigen::VectorXd::Constant(1, 1.0));
  Simulator simulator(filter, std::move(context));
  simulator.set_integrator(std::make_unique<RungeKutta4Integrator>(1e-3));
  simulator.AdvanceTo(0.5);
  const double expected = 2.0 - std::exp(-0.5 / 0.25);
  EXPECT_NEAR(filter.get_output_port(0).Eval(simulator.get_context())[0], expected, 1e-10);
  EXPECT_FALSE(filter.HasDirectFeedthrough(0, 0));
  EXPECT_THAT([] { LowPassFilter bad("bad", 0.0, 1); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("time constant must be positive")));
}

}  // namespace
}  // namespace marlo::systems
