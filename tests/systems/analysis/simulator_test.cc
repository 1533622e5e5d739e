#include "systems/analysis/simulator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>

#include "systems/analysis/dormand_prince45_integrator.h"
#include "systems/analysis/runge_kutta4_integrator.h"

namespace marlo::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kG = 9.81;

// A ball dropped from 1 m; at each impact v <- -e v (a witness function on
// the height triggers the impact map as an unrestricted update).
class BouncingBall : public LeafSystem {
 public:
  explicit BouncingBall(double restitution) : LeafSystem("ball"), e_(restitution) {
    DeclareContinuousState(Eigen::Vector2d(1.0, 0.0));
    impacts_ = DeclareScratch(std::vector<double>{});
    DeclareWitnessFunction(
        "touchdown", WitnessDirection::kPositiveToNegative,
        [](const Context& context) { return context.get_continuous_state()[0]; },
        [this](const Context& context, State* next) {
          next->get_mutable_continuous_state()[1] = -e_ * context.get_continuous_state()[1];
          context.get_scratch<std::vector<double>>(impacts_).push_back(context.get_time());
        });
  }
  const std::vector<double>& impacts(const Context& context) const {
    return context.get_scratch<std::vector<double>>(impacts_);
  }

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override {
    (*xdot)[0] = context.get_continuous_state()[1];
    (*xdot)[1] = -kG;
  }
  double e_;
  int impacts_;
};

std::vector<double> ClosedFormImpactTimes(double e, int n) {
  std::vector<double> times;
  const double t1 = std::sqrt(2.0 / kG);
  double t = t1, v = kG * t1;
  for (int i = 0; i < n; ++i) {
    times.push_back(t);
    v *= e;
    t += 2 * v / kG;
  }
  return times;
}

void ExpectImpactTimes(std::unique_ptr<Integrator> integrator) {
  BouncingBall ball(0.8);
  Simulator simulator(ball);
  simulator.set_integrator(std::move(integrator));
  simulator.AdvanceTo(3.0);
  const std::vector<double>& impacts = ball.impacts(simulator.get_context());
  const std::vector<double> expected = ClosedFormImpactTimes(0.8, 5);
  ASSERT_GE(impacts.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(impacts[i], expected[i], 1e-9) << "impact " << i;
  }
  EXPECT_EQ(simulator.statistics().witness_triggers, static_cast<long>(impacts.size()));
}

TEST(SimulatorTest, BouncingBallImpactTimesMatchClosedFormWithRk4) {
  ExpectImpactTimes(std::make_unique<RungeKutta4Integrator>(1e-3));
}

TEST(SimulatorTest, BouncingBallImpactTimesMatchClosedFormWithDormandPrince) {
  ExpectImpactTimes(std::make_unique<DormandPrince45Integrator>(1e-8, 0.05));
}

TEST(SimulatorTest, MonitorStopsTheRunWithItsReason) {
  BouncingBall ball(0.8);
  Simulator simulator(ball);
  simulator.set_monitor([](const Context& context) {
    return context.get_continuous_state()[1] > 0 ? MonitorStatus::Stop("bounced")
                                                 : MonitorStatus::Continue();
  });
  const AdvanceResult result = simulator.AdvanceTo(3.0);
  EXPECT_TRUE(result.stopped_by_monitor);
  EXPECT_EQ(result.stop_reason, "bounced");
  // The impact map runs at the start of the step after the crossing, so the
  // monitor sees the upward velocity one step after the impact.
  const double impact = std::sqrt(2.0 / kG);
  EXPECT_GT(result.time, impact);
  EXPECT_LE(result.time, impact + 0.01 + 1e-12);
  EXPECT_GT(simulator.get_context().get_continuous_state()[1], 0);
}

TEST(SimulatorTest, RealtimeRatePacesToTheWallClock) {
  BouncingBall ball(0.8);
  Simulator simulator(ball);
  simulator.set_target_realtime_rate(2.0);
  const auto start = std::chrono::steady_clock::now();
  simulator.AdvanceTo(0.2);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Pacing sleeps until the wall clock catches up, so it cannot be faster.
  EXPECT_GE(wall, 0.1);
  EXPECT_THAT([&] { simulator.set_target_realtime_rate(-1); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("real-time rate must be >= 0")));
}

// At a tiny rate the pacing wait is endless (1e-300: the due time is past any
// clock), and an interrupt must still end it: here raised by the monitor of
// the first step, so the run stops in that step's pacing sleep.
TEST(SimulatorTest, AnInterruptEndsThePacingWaitAtAnyRate) {
  for (double rate : {1e-300, 1e-3}) {
    BouncingBall ball(0.8);
    Simulator simulator(ball);
    std::atomic<bool> interrupt{false};
    simulator.set_interrupt_flag(&interrupt);
    simulator.set_target_realtime_rate(rate);
    int steps = 0;
    simulator.set_monitor([&](const Context&) {
      ++steps;
      interrupt.store(true);
      return MonitorStatus::Continue();
    });
    const AdvanceResult result = simulator.AdvanceTo(1.0);
    EXPECT_TRUE(result.interrupted) << rate;
    EXPECT_FALSE(result.stopped_by_monitor);
    EXPECT_EQ(steps, 1);
    EXPECT_GT(result.time, 0);
    EXPECT_LT(result.time, 1.0);
  }
}

TEST(SimulatorTest, ARaisedInterruptStopsAfterTheCurrentStep) {
  BouncingBall ball(0.8);
  Simulator simulator(ball);
  std::atomic<bool> interrupt{true};
  simulator.set_interrupt_flag(&interrupt);
  const AdvanceResult result = simulator.AdvanceTo(1.0);
  EXPECT_TRUE(result.interrupted);
  EXPECT_LE(result.time, 0.01 + 1e-12);  // one step of at most the 10 ms max step
}

TEST(SimulatorTest, StatisticsAndErrors) {
  BouncingBall ball(0.8);
  Simulator simulator(ball);
  simulator.AdvanceTo(1.0);
  const SimulatorStatistics& stats = simulator.statistics();
  EXPECT_GT(stats.steps, 0);
  EXPECT_GT(stats.integrator_steps, 0);
  EXPECT_EQ(stats.unrestricted_updates, stats.witness_triggers);
  EXPECT_DOUBLE_EQ(stats.simulated_time_s, 1.0);
  EXPECT_GT(stats.realtime_factor(), 0);
  EXPECT_THAT([&] { simulator.AdvanceTo(0.5); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("already at t = 1.0")));
}

}  // namespace
}  // namespace marlo::systems
