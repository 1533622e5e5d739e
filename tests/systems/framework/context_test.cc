#include "systems/framework/context.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/framework/diagram_builder.h"
#include "systems/primitives/constant_vector_source.h"
#include "systems/primitives/gain.h"
#include "systems/primitives/zero_order_hold.h"

namespace marlo::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ContextTest, DiagramContextIsATreeSharingTime) {
  DiagramBuilder builder("root");
  auto* source = builder.AddSystem<ConstantVectorSource>("source", Eigen::Vector2d(1, 2));
  auto* hold = builder.AddSystem<ZeroOrderHold>("hold", 0.1, 2);
  builder.Connect(source->get_output_port(0), hold->get_input_port(0));
  builder.ExportOutput(hold->get_output_port(0), "y");
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  EXPECT_EQ(context->num_subcontexts(), 2);
  context->SetTime(1.5);
  EXPECT_EQ(diagram->GetSubsystemContext(*hold, *context).get_time(), 1.5);
  EXPECT_EQ(diagram->GetSubsystemContext(*hold, *context).parent(), context.get());

  Context& hold_context = diagram->GetMutableSubsystemContext(*hold, context.get());
  hold_context.get_mutable_discrete_state(0) = Eigen::Vector2d(5, 6);
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context), Eigen::Vector2d(5, 6));

  // A clone is independent and bound to the same system.
  auto clone = context->Clone();
  diagram->GetMutableSubsystemContext(*hold, clone.get()).get_mutable_discrete_state(0) =
      Eigen::Vector2d(7, 8);
  EXPECT_EQ(diagram->get_output_port(0).Eval(*clone), Eigen::Vector2d(7, 8));
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context), Eigen::Vector2d(5, 6));
  EXPECT_EQ(clone->get_time(), 1.5);
}

TEST(ContextTest, SubsystemContextOfAForeignSystemIsAnError) {
  DiagramBuilder builder("root");
  auto* gain = builder.AddSystem<Gain>("gain", 2.0, 1);
  builder.ExportInput(gain->get_input_port(0), "u");
  auto diagram = builder.Build();
  Gain stranger("stranger", 1.0, 1);
  auto context = diagram->CreateDefaultContext();
  EXPECT_THAT(
      [&] { diagram->GetSubsystemContext(stranger, *context); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("'stranger' is not part of diagram 'root'")));
  EXPECT_THAT(
      [&] { context->get_numeric_parameter(0); },
      ThrowsMessage<std::out_of_range>(HasSubstr("numeric parameter 0 requested but there are 0")));
}

}  // namespace
}  // namespace marlo::systems
