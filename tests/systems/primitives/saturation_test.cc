#include "systems/primitives/saturation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace marlo::systems {
namespace {

TEST(SaturationTest, ClampsEachElement) {
  Saturation sat("sat", Eigen::Vector2d(-1, -5), Eigen::Vector2d(1, 5));
  auto context = sat.CreateDefaultContext();
  sat.get_input_port(0).FixValue(context.get(), Eigen::Vector2d(3, -7));
  EXPECT_EQ(sat.get_output_port(0).Eval(*context), Eigen::Vector2d(1, -5));
  EXPECT_THAT([] { Saturation bad("bad", Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("element 0 has lower 1.000000 above upper 0.000000")));
}

}  // namespace
}  // namespace marlo::systems
