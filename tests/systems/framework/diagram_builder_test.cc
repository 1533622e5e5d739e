#include "systems/framework/diagram_builder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/primitives/adder.h"
#include "systems/primitives/constant_vector_source.h"
#include "systems/primitives/gain.h"
#include "systems/primitives/pass_through.h"
#include "systems/primitives/zero_order_hold.h"

namespace marlo::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

struct Message {
  double x = 0;
};

class MessageSource : public LeafSystem {
 public:
  MessageSource() : LeafSystem("messages") {
    DeclareAbstractOutputPort<Message>("out", Message{},
                                       [](const Context& c, Message* m) { m->x = c.get_time(); });
  }
};

class MessageReader : public LeafSystem {
 public:
  explicit MessageReader(bool optional = false) : LeafSystem("reader") {
    DeclareAbstractInputPort<Message>("in", optional);
    DeclareVectorOutputPort("x", 1, [this](const Context& c, Eigen::VectorXd* y) {
      (*y)[0] = get_input_port(0).HasValue(c) ? get_input_port(0).Eval<Message>(c).x : -1.0;
    });
  }
};

TEST(DiagramBuilderTest, WiresExportsAndNests) {
  DiagramBuilder inner_builder("inner");
  auto* gain = inner_builder.AddSystem<Gain>("gain", 3.0, 2);
  inner_builder.ExportInput(gain->get_input_port(0), "u");
  inner_builder.ExportOutput(gain->get_output_port(0), "y");
  auto inner = inner_builder.Build();
  EXPECT_TRUE(inner->HasDirectFeedthrough(0, 0));

  DiagramBuilder builder("outer");
  auto* source = builder.AddSystem<ConstantVectorSource>("source", Eigen::Vector2d(1, 2));
  auto* nested = builder.AddSystem(std::move(inner));
  auto* adder = builder.AddSystem<Adder>("adder", 2, 2);
  builder.Connect(source->get_output_port(0), nested->GetInputPort("u"));
  builder.Connect(nested->GetOutputPort("y"), adder->get_input_port(0));
  builder.ExportInput(adder->get_input_port(1), "offset");
  builder.ExportOutput(adder->get_output_port(0), "sum");
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  diagram->GetInputPort("offset").FixValue(context.get(), Eigen::Vector2d(10, 20));
  EXPECT_EQ(diagram->GetOutputPort("sum").Eval(*context), Eigen::Vector2d(13, 26));
  EXPECT_TRUE(diagram->HasDirectFeedthrough(0, 0));
  EXPECT_EQ(&diagram->GetSubsystemByName("inner"), nested);
  // A nested subsystem's context is found through the tree.
  EXPECT_EQ(diagram->GetSubsystemContext(*gain, *context).system_name(), "gain");
}

TEST(DiagramBuilderTest, ExportedInputCanFeedSeveralInputs) {
  DiagramBuilder builder("fan");
  auto* a = builder.AddSystem<Gain>("a", 2.0, 1);
  auto* b = builder.AddSystem<Gain>("b", 3.0, 1);
  EXPECT_EQ(builder.ExportInput(a->get_input_port(0), "u"), 0);
  EXPECT_EQ(builder.ExportInput(b->get_input_port(0), "u"), 0);
  builder.ExportOutput(a->get_output_port(0), "ya");
  builder.ExportOutput(b->get_output_port(0), "yb");
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  diagram->get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Constant(1, 1.0));
  EXPECT_EQ(diagram->GetOutputPort("yb").Eval(*context)[0], 3.0);
}

TEST(DiagramBuilderTest, AbstractPortsCarryTypedValues) {
  DiagramBuilder builder("typed");
  auto* source = builder.AddSystem<MessageSource>();
  auto* reader = builder.AddSystem<MessageReader>();
  builder.Connect(source->get_output_port(0), reader->get_input_port(0));
  builder.ExportOutput(reader->get_output_port(0), "x");
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  context->SetTime(2.5);
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context)[0], 2.5);
}

TEST(DiagramBuilderTest, SizeMismatchNamesBothPorts) {
  DiagramBuilder builder("d");
  auto* source = builder.AddSystem<ConstantVectorSource>("source", Eigen::Vector3d::Zero());
  auto* gain = builder.AddSystem<Gain>("gain", 1.0, 2);
  EXPECT_THAT([&] { builder.Connect(source->get_output_port(0), gain->get_input_port(0)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "cannot connect 'source.y' (vector of size 3) to 'gain.u' (vector of size 2): "
                  "input expects vector of size 2, output provides vector of size 3")));
}

TEST(DiagramBuilderTest, TypeMismatchNamesBothTypes) {
  DiagramBuilder builder("d");
  auto* source = builder.AddSystem<ConstantVectorSource>("source", Eigen::Vector2d::Zero());
  auto* reader = builder.AddSystem<MessageReader>();
  EXPECT_THAT([&] { builder.Connect(source->get_output_port(0), reader->get_input_port(0)); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("input expects abstract value of type marlo::systems::(anonymous "
                            "namespace)::Message, output provides vector of size 2")));
}

TEST(DiagramBuilderTest, DoubleConnectionIsRejected) {
  DiagramBuilder builder("d");
  auto* a = builder.AddSystem<ConstantVectorSource>("a", Eigen::Vector2d::Zero());
  auto* b = builder.AddSystem<ConstantVectorSource>("b", Eigen::Vector2d::Zero());
  auto* gain = builder.AddSystem<Gain>("gain", 1.0, 2);
  builder.Connect(a->get_output_port(0), gain->get_input_port(0));
  EXPECT_THAT([&] { builder.Connect(b->get_output_port(0), gain->get_input_port(0)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "input port 'gain.u' (vector of size 2) is already fed by output port 'a.y'")));
  EXPECT_THAT([&] { builder.ExportInput(gain->get_input_port(0), "u"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("already fed by output port 'a.y'")));
}

TEST(DiagramBuilderTest, UnconnectedRequiredInputIsABuildError) {
  DiagramBuilder builder("controller");
  builder.AddSystem<Gain>("gain", 1.0, 2);
  builder.AddSystem<MessageReader>();
  EXPECT_THAT([&] { builder.Build(); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("DiagramBuilder 'controller': required input ports are not connected: "
                            "'gain.u' (vector of size 2), 'reader.in' (abstract value of type")));
}

TEST(DiagramBuilderTest, OptionalInputMayStayOpen) {
  DiagramBuilder builder("d");
  auto* reader = builder.AddSystem<MessageReader>(true);
  builder.ExportOutput(reader->get_output_port(0), "x");
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context)[0], -1.0);
}

TEST(DiagramBuilderTest, AlgebraicLoopIsReportedAsAChainOfPorts) {
  DiagramBuilder builder("loop");
  auto* a = builder.AddSystem<Gain>("a", 1.0, 1);
  auto* b = builder.AddSystem<PassThrough>("b", 1);
  auto* c = builder.AddSystem<Adder>("c", 2, 1);
  auto* source = builder.AddSystem<ConstantVectorSource>("source", Eigen::VectorXd::Zero(1));
  builder.Connect(a->get_output_port(0), b->get_input_port(0));
  builder.Connect(b->get_output_port(0), c->get_input_port(0));
  builder.Connect(source->get_output_port(0), c->get_input_port(1));
  builder.Connect(c->get_output_port(0), a->get_input_port(0));
  EXPECT_THAT([&] { builder.Build(); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "algebraic loop through direct feedthrough: a.y -> b.u -> b.y -> c.u0 -> c.y "
                  "-> a.u -> a.y")));
}

TEST(DiagramBuilderTest, LoopThroughAStatefulBlockIsFine) {
  DiagramBuilder builder("loop");
  auto* gain = builder.AddSystem<Gain>("gain", 0.5, 1);
  auto* hold = builder.AddSystem<ZeroOrderHold>("hold", 0.1, 1);
  builder.Connect(gain->get_output_port(0), hold->get_input_port(0));
  builder.Connect(hold->get_output_port(0), gain->get_input_port(0));
  EXPECT_NO_THROW(builder.Build());
}

TEST(DiagramBuilderTest, NamesMustBeUniqueAndBuildIsSingleUse) {
  DiagramBuilder builder("d");
  builder.AddSystem<Gain>("gain", 1.0, 1);
  EXPECT_THAT(
      [&] { builder.AddSystem<Gain>("gain", 2.0, 1); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("a system named 'gain' was already added")));
  auto* p = builder.AddSystem<PassThrough>("p", 1);
  builder.ExportInput(p->get_input_port(0), "u");
  builder.ExportOutput(p->get_output_port(0), "y");
  EXPECT_THAT(
      [&] { builder.ExportOutput(p->get_output_port(0), "y"); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("an output named 'y' was already exported")));
  EXPECT_THAT(
      [&] { builder.ExportInput(p->get_input_port(0), "u2"); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("already fed by diagram input 'd.u'")));
}

TEST(DiagramBuilderTest, ForeignSystemsAreRejected) {
  DiagramBuilder builder("d");
  Gain stranger("stranger", 1.0, 1);
  auto* gain = builder.AddSystem<Gain>("gain", 1.0, 1);
  EXPECT_THAT([&] { builder.Connect(stranger.get_output_port(0), gain->get_input_port(0)); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("belongs to system 'stranger', which was not added to this builder")));
  builder.ExportInput(gain->get_input_port(0), "u");
  builder.Build();
  EXPECT_THAT([&] { builder.Build(); },
              ThrowsMessage<std::logic_error>(HasSubstr("Build() was already called")));
}

}  // namespace
}  // namespace marlo::systems
