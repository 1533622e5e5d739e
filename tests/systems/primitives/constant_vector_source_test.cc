#include "systems/primitives/constant_vector_source.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace marlo::systems {
namespace {

TEST(ConstantVectorSourceTest, OutputsItsValueWhichAContextMayChange) {
  ConstantVectorSource source("source", Eigen::Vector3d(1, 2, 3), {"a", "b", "c"});
  auto context = source.CreateDefaultContext();
  EXPECT_EQ(source.get_output_port(0).Eval(*context), Eigen::Vector3d(1, 2, 3));
  source.SetValue(context.get(), Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(source.get_output_port(0).Eval(*context), Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(source.get_output_port(0).element_names()[1], "b");
  EXPECT_THAT([&] { source.SetValue(context.get(), Eigen::Vector2d(1, 2)); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("value of size 2 for an output of size 3")));
}

}  // namespace
}  // namespace marlo::systems
