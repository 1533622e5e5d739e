#include "systems/primitives/pass_through.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace marlo::systems {
namespace {

TEST(PassThroughTest, CopiesItsInput) {
  PassThrough pass("pass", 2);
  auto context = pass.CreateDefaultContext();
  pass.get_input_port(0).FixValue(context.get(), Eigen::Vector2d(3, 4));
  EXPECT_EQ(pass.get_output_port(0).Eval(*context), Eigen::Vector2d(3, 4));
  EXPECT_TRUE(pass.HasDirectFeedthrough(0, 0));
}

}  // namespace
}  // namespace marlo::systems
