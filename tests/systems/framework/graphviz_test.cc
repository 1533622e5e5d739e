#include "systems/framework/graphviz.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/framework/atomic_file.h"
#include "systems/framework/diagram_builder.h"
#include "systems/primitives/gain.h"
#include "systems/primitives/zero_order_hold.h"

namespace marlo::systems {
namespace {

using ::testing::HasSubstr;

TEST(GraphvizTest, DiagramBecomesClustersRecordsAndEdges) {
  DiagramBuilder inner_builder("inner");
  auto* gain = inner_builder.AddSystem<Gain>("gain", 2.0, 3);
  inner_builder.ExportInput(gain->get_input_port(0), "u");
  inner_builder.ExportOutput(gain->get_output_port(0), "y");
  DiagramBuilder builder("outer");
  auto* inner = builder.AddSystem(inner_builder.Build());
  auto* hold = builder.AddSystem<ZeroOrderHold>("hold", 0.01, 3);
  builder.Connect(inner->get_output_port(0), hold->get_input_port(0));
  builder.Connect(hold->get_output_port(0), inner->get_input_port(0));
  auto diagram = builder.Build();
  const std::string dot = ToGraphviz(*diagram);
  EXPECT_THAT(dot, HasSubstr("digraph \"outer\""));
  EXPECT_THAT(dot, HasSubstr("subgraph cluster_s"));
  EXPECT_THAT(dot, HasSubstr("label=\"inner\""));
  EXPECT_THAT(dot, HasSubstr("<u0> u [3]}|hold|{<y0> y [3]}"));
  const std::string hold_node = "s" + std::to_string(hold->id());
  const std::string inner_node = "s" + std::to_string(inner->id());
  EXPECT_THAT(dot, HasSubstr(inner_node + "_y0 -> " + hold_node + ":u0"));
  EXPECT_THAT(dot, HasSubstr(hold_node + ":y0 -> " + inner_node + "_u0"));

  const auto path = std::filesystem::temp_directory_path() / "marlo_graphviz_test" / "d.dot";
  WriteGraphviz(*diagram, path);
  EXPECT_EQ(ReadFile(path), dot);
  std::filesystem::remove_all(path.parent_path());
}

}  // namespace
}  // namespace marlo::systems
