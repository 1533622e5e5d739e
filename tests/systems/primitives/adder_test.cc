#include "systems/primitives/adder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace marlo::systems {
namespace {

TEST(AdderTest, SumsItsInputs) {
  Adder adder("adder", 3, 2);
  auto context = adder.CreateDefaultContext();
  adder.get_input_port(0).FixValue(context.get(), Eigen::Vector2d(1, 2));
  adder.get_input_port(1).FixValue(context.get(), Eigen::Vector2d(10, 20));
  adder.get_input_port(2).FixValue(context.get(), Eigen::Vector2d(100, 200));
  EXPECT_EQ(adder.get_output_port(0).Eval(*context), Eigen::Vector2d(111, 222));
  EXPECT_TRUE(adder.HasDirectFeedthrough(2, 0));
  EXPECT_THAT([] { Adder bad("bad", 0, 1); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                                  ::testing::HasSubstr("at least one input")));
}

}  // namespace
}  // namespace marlo::systems
