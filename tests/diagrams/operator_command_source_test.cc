#include "diagrams/operator_command_source.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "diagrams/walking_simulation.h"
#include "systems/framework/context.h"

namespace marlo::diagrams {
namespace {

TEST(OperatorCommandSourceTest, HoldsSpeedAndHeadingPiecewiseConstant) {
  const OperatorCommandSource source({{0, 0.0, 0.0}, {5, 0.5, 0.3}, {10, -0.3, -0.2}});
  auto context = source.CreateDefaultContext();
  const auto command_at = [&](double t) {
    context->SetTime(t);
    return source.GetOutputPort("command").Eval<systems::OperatorCommand>(*context);
  };
  EXPECT_EQ(command_at(4.999).target_speed, 0.0);
  EXPECT_EQ(command_at(4.999).target_heading, 0.0);
  EXPECT_EQ(command_at(5.0).target_speed, 0.5);
  EXPECT_EQ(command_at(5.0).target_heading, 0.3);
  EXPECT_EQ(command_at(12).target_speed, -0.3);
  EXPECT_EQ(command_at(12).target_heading, -0.2);
  EXPECT_FALSE(command_at(12).stop);
  EXPECT_EQ(source.HeadingAt(7), 0.3);
  EXPECT_EQ(source.SpeedAt(7), 0.5);
}

TEST(OperatorCommandSourceTest, RefusesANonFiniteHeading) {
  EXPECT_THAT(
      [] {
        OperatorCommandSource source({{0, 0.5, std::nan("")}});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::HasSubstr("speed_profile[0] must have a finite speed and heading")));
}

}  // namespace
}  // namespace marlo::diagrams
