#include "systems/primitives/multiplexer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace marlo::systems {
namespace {

TEST(MultiplexerTest, StacksAndSplits) {
  Multiplexer mux("mux", {1, 2});
  auto c1 = mux.CreateDefaultContext();
  mux.get_input_port(0).FixValue(c1.get(), Eigen::VectorXd::Constant(1, 7));
  mux.get_input_port(1).FixValue(c1.get(), Eigen::Vector2d(8, 9));
  EXPECT_EQ(mux.get_output_port(0).Eval(*c1), Eigen::Vector3d(7, 8, 9));

  Demultiplexer demux("demux", {2, 1});
  auto c2 = demux.CreateDefaultContext();
  demux.get_input_port(0).FixValue(c2.get(), Eigen::Vector3d(7, 8, 9));
  EXPECT_EQ(demux.GetOutputPort("y0").Eval(*c2), Eigen::Vector2d(7, 8));
  EXPECT_EQ(demux.GetOutputPort("y1").Eval(*c2)[0], 9);
}

}  // namespace
}  // namespace marlo::systems
