// The documented order of events inside one step (simulator.h), checked on a
// two-rate diagram: a 1 kHz controller and a 500 Hz estimator.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "systems/analysis/simulator.h"
#include "systems/framework/diagram_builder.h"

namespace marlo::systems {
namespace {

using EventLog = std::vector<std::string>;

std::string At(const std::string& what, double t) {
  std::ostringstream out;
  out << what << "@" << t;
  return out.str();
}

// Counts its own updates (500 Hz).
class Estimator : public LeafSystem {
 public:
  explicit Estimator(EventLog* log) : LeafSystem("estimator") {
    DeclareDiscreteState(Eigen::VectorXd::Zero(1));
    DeclareVectorOutputPort(
        "count", 1, [](const Context& c, Eigen::VectorXd* y) { *y = c.get_discrete_state(0); },
        DirectFeedthrough::None());
    DeclarePeriodicDiscreteUpdateEvent(
        0.002, 0, [this, log](const Context& c, DiscreteValues* next) {
          log->push_back(At("estimator", c.get_time()));
          times.push_back(c.get_time());
          next->get_mutable_vector(0)[0] = c.get_discrete_state(0)[0] + 1;
        });
  }
  mutable std::vector<double> times;
};

// Copies the estimator's count (1 kHz).
class Controller : public LeafSystem {
 public:
  explicit Controller(EventLog* log) : LeafSystem("controller") {
    DeclareVectorInputPort("count", 1);
    DeclareDiscreteState(Eigen::VectorXd::Zero(1));
    DeclareVectorOutputPort(
        "copy", 1, [](const Context& c, Eigen::VectorXd* y) { *y = c.get_discrete_state(0); },
        DirectFeedthrough::None());
    DeclarePeriodicDiscreteUpdateEvent(0.001, 0,
                                       [this, log](const Context& c, DiscreteValues* next) {
                                         log->push_back(At("controller", c.get_time()));
                                         times.push_back(c.get_time());
                                         next->get_mutable_vector(0) = get_input_port(0).Eval(c);
                                       });
    DeclarePeriodicUnrestrictedUpdateEvent(
        0.001, 0, [log](const Context& c, State*) { log->push_back(At("mode", c.get_time())); });
    DeclareInitializationUnrestrictedUpdateEvent(
        [log](const Context& c, State*) { log->push_back(At("init-unrestricted", c.get_time())); });
    DeclareInitializationDiscreteUpdateEvent([log](const Context& c, DiscreteValues*) {
      log->push_back(At("init-discrete", c.get_time()));
    });
  }
  mutable std::vector<double> times;
};

// Publishes at 1 kHz what it sees of both.
class Recorder : public LeafSystem {
 public:
  explicit Recorder(EventLog* log) : LeafSystem("recorder") {
    DeclareVectorInputPort("count", 1);
    DeclareVectorInputPort("copy", 1);
    DeclarePeriodicPublishEvent(0.001, 0, [this, log](const Context& c) {
      log->push_back(At("publish", c.get_time()));
      seen.push_back({c.get_time(), get_input_port(0).Eval(c)[0], get_input_port(1).Eval(c)[0]});
    });
    DeclareInitializationPublishEvent(
        [log](const Context& c) { log->push_back(At("init-publish", c.get_time())); });
  }
  struct Seen {
    double t, count, copy;
  };
  mutable std::vector<Seen> seen;
};

TEST(SimulatorEventsTest, TwoRateDiagramFollowsTheDocumentedOrder) {
  EventLog log;
  DiagramBuilder builder("two_rate");
  auto* estimator = builder.AddSystem<Estimator>(&log);
  auto* controller = builder.AddSystem<Controller>(&log);
  auto* recorder = builder.AddSystem<Recorder>(&log);
  builder.Connect(estimator->get_output_port(0), controller->get_input_port(0));
  builder.Connect(estimator->get_output_port(0), recorder->get_input_port(0));
  builder.Connect(controller->get_output_port(0), recorder->get_input_port(1));
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.Initialize();
  simulator.AdvanceTo(0.010);

  // Sample times are exactly k * period: the rates coincide every 2 ms.
  ASSERT_EQ(controller->times.size(), 10u);  // 0 .. 9 ms; AdvanceTo(10 ms) stops before 10 ms
  for (int k = 0; k < 10; ++k) EXPECT_EQ(controller->times[k], k * 0.001);
  ASSERT_EQ(estimator->times.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(estimator->times[k], k * 0.002);
  EXPECT_EQ(controller->times[4], estimator->times[2]);

  // The order at the start and inside a step.
  const EventLog expected_start = {"init-unrestricted@0", "init-discrete@0",  "init-publish@0",
                                   "publish@0",           "mode@0",           "estimator@0",
                                   "controller@0",        "publish@0.001",    "mode@0.001",
                                   "controller@0.001",    "publish@0.002",    "mode@0.002",
                                   "estimator@0.002",     "controller@0.002", "publish@0.003"};
  ASSERT_GE(log.size(), expected_start.size());
  EXPECT_EQ(EventLog(log.begin(), log.begin() + expected_start.size()), expected_start);

  // Discrete updates of one instant are simultaneous: the controller copies
  // the estimator's count from before the estimator's own update. A publish
  // sees the state before the updates of its instant.
  ASSERT_EQ(recorder->seen.size(), 11u);  // 0 .. 10 ms
  for (std::size_t k = 0; k < recorder->seen.size(); ++k) {
    const auto& s = recorder->seen[k];
    EXPECT_EQ(s.t, k * 0.001);
    const int ki = static_cast<int>(k);
    EXPECT_EQ(s.count, (ki + 1) / 2) << "k = " << k;         // estimator updates before k ms
    EXPECT_EQ(s.copy, ki == 0 ? 0 : ki / 2) << "k = " << k;  // copy made at k-1 ms
  }
}

TEST(SimulatorEventsTest, OffsetsShiftTheFirstSample) {
  class Ticker : public LeafSystem {
   public:
    Ticker() : LeafSystem("ticker") {
      DeclarePeriodicPublishEvent(0.01, 0.005,
                                  [this](const Context& c) { times.push_back(c.get_time()); });
    }
    mutable std::vector<double> times;
  } ticker;
  Simulator simulator(ticker);
  simulator.AdvanceTo(0.05);
  ASSERT_EQ(ticker.times.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(ticker.times[k], 0.005 + k * 0.01);
}

}  // namespace
}  // namespace marlo::systems
