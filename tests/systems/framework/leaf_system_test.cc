#include "systems/framework/leaf_system.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace marlo::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

struct Command {
  double speed = 0;
  bool stop = false;
};

// A block with every kind of declaration.
class Everything : public LeafSystem {
 public:
  Everything() : LeafSystem("everything") {
    DeclareVectorInputPort("u", 2, {{"a", "b"}, false});
    DeclareAbstractInputPort<Command>("command");
    DeclareVectorInputPort("extra", 1, {{}, true});
    DeclareVectorOutputPort("sum", 1, &Everything::CalcSum, DirectFeedthrough::From({"u"}));
    DeclareAbstractOutputPort<Command>("echo", Command{}, &Everything::CalcEcho,
                                       DirectFeedthrough::From({"command"}));
    DeclareVectorOutputPort("state", 3, &Everything::CalcState, DirectFeedthrough::None(),
                            {"x0", "x1", "x2"});
    DeclareContinuousState(Eigen::Vector3d(1, 2, 3));
    discrete_ = DeclareDiscreteState(Eigen::VectorXd::Constant(1, 7));
    abstract_ = DeclareAbstractState(std::string("hello"));
    parameter_ = DeclareNumericParameter(Eigen::VectorXd::Constant(1, 0.5));
  }
  int discrete_, abstract_, parameter_;
  mutable int sum_evaluations = 0;

 private:
  void CalcSum(const Context& context, Eigen::VectorXd* y) const {
    ++sum_evaluations;
    (*y)[0] = get_input_port(0).Eval(context).sum() * context.get_numeric_parameter(0)[0];
  }
  void CalcEcho(const Context& context, Command* out) const {
    *out = get_input_port(1).Eval<Command>(context);
  }
  void CalcState(const Context& context, Eigen::VectorXd* y) const {
    *y = context.get_continuous_state();
  }
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override {
    *xdot = -context.get_continuous_state();
  }
};

TEST(LeafSystemTest, DeclaredPortsAndDefaults) {
  Everything system;
  EXPECT_EQ(system.num_input_ports(), 3);
  EXPECT_EQ(system.num_output_ports(), 3);
  EXPECT_EQ(system.GetInputPort("u").size(), 2);
  EXPECT_EQ(system.GetInputPort("u").element_names()[1], "b");
  EXPECT_EQ(system.GetInputPort("command").kind(), PortKind::kAbstract);
  EXPECT_TRUE(system.GetInputPort("extra").is_optional());
  EXPECT_EQ(system.GetOutputPort("state").element_names()[2], "x2");
  auto context = system.CreateDefaultContext();
  EXPECT_EQ(context->get_continuous_state(), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(context->get_discrete_state(system.discrete_)[0], 7);
  EXPECT_EQ(context->get_abstract_state<std::string>(system.abstract_), "hello");
  EXPECT_EQ(context->get_numeric_parameter(system.parameter_)[0], 0.5);
  EXPECT_EQ(system.num_continuous_states(), 3);
}

TEST(LeafSystemTest, FixedInputsFeedOutputsAndOutputsAreMemoized) {
  Everything system;
  auto context = system.CreateDefaultContext();
  system.GetInputPort("u").FixValue(context.get(), Eigen::Vector2d(1, 3));
  system.GetInputPort("command").FixValue(context.get(), Command{0.8, false});
  EXPECT_DOUBLE_EQ(system.GetOutputPort("sum").Eval(*context)[0], 2.0);
  EXPECT_DOUBLE_EQ(system.GetOutputPort("sum").Eval(*context)[0], 2.0);
  EXPECT_EQ(system.sum_evaluations, 1);  // memoized
  context->get_mutable_numeric_parameter(0)[0] = 1.0;
  EXPECT_DOUBLE_EQ(system.GetOutputPort("sum").Eval(*context)[0], 4.0);
  EXPECT_EQ(system.sum_evaluations, 2);  // a mutation invalidated the memo
  EXPECT_DOUBLE_EQ(system.GetOutputPort("echo").Eval<Command>(*context).speed, 0.8);
  EXPECT_FALSE(system.GetInputPort("extra").HasValue(*context));
  EXPECT_TRUE(system.GetInputPort("u").HasValue(*context));
}

TEST(LeafSystemTest, FeedthroughFollowsDeclarations) {
  Everything system;
  const int u = system.GetInputPort("u").get_index();
  const int command = system.GetInputPort("command").get_index();
  const int sum = system.GetOutputPort("sum").get_index();
  const int state = system.GetOutputPort("state").get_index();
  EXPECT_TRUE(system.HasDirectFeedthrough(u, sum));
  EXPECT_FALSE(system.HasDirectFeedthrough(command, sum));
  EXPECT_FALSE(system.HasDirectFeedthrough(u, state));
}

TEST(LeafSystemTest, ErrorsNameThePortAndWhatWasExpected) {
  Everything system;
  auto context = system.CreateDefaultContext();
  EXPECT_THAT(
      [&] { system.GetOutputPort("sum").Eval(*context); },
      ThrowsMessage<std::logic_error>(HasSubstr("'everything.u' (vector of size 2) has no value")));
  EXPECT_THAT([&] { system.GetInputPort("u").FixValue(context.get(), Eigen::Vector3d::Zero()); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("expects a vector of size 2 but was fixed to one of size 3")));
  EXPECT_THAT([&] { system.GetInputPort("command").FixValue(context.get(), 3.0); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("carries abstract value of type marlo::systems::(anonymous "
                            "namespace)::Command but was fixed to a value of type double")));
  EXPECT_THAT([&] { system.GetInputPort("nope"); },
              ThrowsMessage<std::out_of_range>(
                  HasSubstr("no input port 'nope'; its input ports are: 'u', 'command', 'extra'")));
  EXPECT_THAT([&] { system.GetOutputPort("echo").Eval(*context); },
              ThrowsMessage<std::logic_error>(HasSubstr("read it with Eval<T>()")));
}

TEST(LeafSystemTest, ContextOfAnotherSystemIsRejected) {
  Everything a;
  class Other : public LeafSystem {
   public:
    Other() : LeafSystem("other") {
      DeclareVectorOutputPort("y", 1, [](const Context&, Eigen::VectorXd* y) { y->setZero(); });
    }
  } b;
  auto context_of_b = b.CreateDefaultContext();
  EXPECT_THAT([&] { a.GetOutputPort("state").Eval(*context_of_b); },
              ThrowsMessage<std::logic_error>(
                  HasSubstr("System 'everything' was given the context of system 'other'")));
}

TEST(LeafSystemTest, OutputOfWrongSizeIsAnError) {
  class Bad : public LeafSystem {
   public:
    Bad() : LeafSystem("bad") {
      DeclareVectorOutputPort("y", 2, [](const Context&, Eigen::VectorXd* y) { y->resize(3); });
    }
  } bad;
  auto context = bad.CreateDefaultContext();
  EXPECT_THAT([&] { bad.get_output_port(0).Eval(*context); },
              ThrowsMessage<std::logic_error>(
                  HasSubstr("produced a vector of size 3 but is declared with size 2")));
}

TEST(LeafSystemTest, BadDeclarationsAreRejected) {
  class Dup : public LeafSystem {
   public:
    explicit Dup(int which) : LeafSystem("dup") {
      if (which == 0) {
        DeclareVectorInputPort("u", 1);
        DeclareVectorInputPort("u", 1);
      } else if (which == 1) {
        DeclarePeriodicPublishEvent(0, 0, [](const Context&) {});
      } else if (which == 2) {
        DeclareVectorInputPort("u", 2, {{"only_one"}, false});
      } else {
        DeclareVectorOutputPort(
            "y", 1, [](const Context&, Eigen::VectorXd*) {}, DirectFeedthrough::From({"missing"}));
      }
    }
  };
  EXPECT_THAT([] { Dup d(0); }, ThrowsMessage<std::invalid_argument>(
                                    HasSubstr("already has an input port named 'u'")));
  EXPECT_THAT([] { Dup d(1); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("period must be positive")));
  EXPECT_THAT([] { Dup d(2); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("1 element names for size 2")));
  Dup d(3);
  EXPECT_THAT([&] { d.HasDirectFeedthrough(0, 0); },
              ThrowsMessage<std::out_of_range>(HasSubstr("input port index 0 out of range")));
  EXPECT_THAT([] { Dup d(1); }, ThrowsMessage<std::invalid_argument>(HasSubstr("'dup'")));
}

}  // namespace
}  // namespace marlo::systems
