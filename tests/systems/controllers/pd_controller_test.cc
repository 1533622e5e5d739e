#include "systems/controllers/pd_controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/analysis/simulator.h"

namespace marlo::systems {
namespace {

TEST(PdControllerTest, SampledSaturatedPdLaw) {
  PdController pd("pd", Eigen::Vector2d(10, 10), Eigen::Vector2d(1, 1), Eigen::Vector2d(5, 100),
                  0.001);
  auto context = pd.CreateDefaultContext();
  pd.GetInputPort("state").FixValue(context.get(), Eigen::Vector4d(0, 0, 0, 0));
  pd.GetInputPort("desired").FixValue(context.get(), Eigen::Vector4d(1, 2, 0.5, 0));
  // Before the first sample the effort is the initial zero.
  EXPECT_EQ(pd.GetOutputPort("effort").Eval(*context), Eigen::Vector2d(0, 0));
  Simulator simulator(pd, std::move(context));
  simulator.AdvanceTo(0.0005);  // the sample at t = 0 has run
  EXPECT_EQ(pd.GetOutputPort("effort").Eval(simulator.get_context()), Eigen::Vector2d(5, 20));
  EXPECT_FALSE(pd.HasDirectFeedthrough(0, 0));
  EXPECT_THAT(
      [] {
        PdController bad("bad", Eigen::Vector2d(1, 1), Eigen::Vector3d(1, 1, 1),
                         Eigen::Vector2d(1, 1), 0.001);
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::HasSubstr("sizes 2, 3, 2 differ")));
}

}  // namespace
}  // namespace marlo::systems
