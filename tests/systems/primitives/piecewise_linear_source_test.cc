#include "systems/primitives/piecewise_linear_source.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace marlo::systems {
namespace {

TEST(PiecewiseLinearSourceTest, InterpolatesOrHolds) {
  std::vector<Eigen::VectorXd> values = {Eigen::VectorXd::Constant(1, 0.0),
                                         Eigen::VectorXd::Constant(1, 1.0),
                                         Eigen::VectorXd::Constant(1, -0.5)};
  PiecewiseLinearSource linear("linear", {0, 5, 10}, values);
  EXPECT_DOUBLE_EQ(linear.ValueAt(-1)[0], 0.0);
  EXPECT_DOUBLE_EQ(linear.ValueAt(2.5)[0], 0.5);
  EXPECT_DOUBLE_EQ(linear.ValueAt(7.5)[0], 0.25);
  EXPECT_DOUBLE_EQ(linear.ValueAt(20)[0], -0.5);
  PiecewiseLinearSource held("held", {0, 5, 10}, values, true);
  EXPECT_DOUBLE_EQ(held.ValueAt(4.9)[0], 0.0);
  EXPECT_DOUBLE_EQ(held.ValueAt(5.0)[0], 1.0);
  auto context = held.CreateDefaultContext();
  context->SetTime(7);
  EXPECT_DOUBLE_EQ(held.get_output_port(0).Eval(*context)[0], 1.0);
  EXPECT_THAT(
      [&] {
        PiecewiseLinearSource bad("bad", {0, 0}, {values[0], values[1]});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::HasSubstr("times must increase strictly")));
  EXPECT_THAT([&] { PiecewiseLinearSource bad("bad", {0}, {}); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("1 times and 0 values")));
}

}  // namespace
}  // namespace marlo::systems
