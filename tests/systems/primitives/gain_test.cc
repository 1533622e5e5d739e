#include "systems/primitives/gain.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace marlo::systems {
namespace {

TEST(GainTest, ScalarAndVectorGains) {
  Gain scalar("scalar", 2.0, 2);
  auto c1 = scalar.CreateDefaultContext();
  scalar.get_input_port(0).FixValue(c1.get(), Eigen::Vector2d(1, -3));
  EXPECT_EQ(scalar.get_output_port(0).Eval(*c1), Eigen::Vector2d(2, -6));
  Gain vector("vector", Eigen::Vector2d(2, 10));
  auto c2 = vector.CreateDefaultContext();
  vector.get_input_port(0).FixValue(c2.get(), Eigen::Vector2d(1, -3));
  EXPECT_EQ(vector.get_output_port(0).Eval(*c2), Eigen::Vector2d(2, -30));
}

}  // namespace
}  // namespace marlo::systems
