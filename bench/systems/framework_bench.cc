// Framework overhead: the per-tick cost of a 10-block discrete diagram at
// 1 kHz, and AdvanceTo over 10 s of a 20-state continuous system.
#include <benchmark/benchmark.h>

#include "systems/analysis/dormand_prince45_integrator.h"
#include "systems/analysis/runge_kutta4_integrator.h"
#include "systems/analysis/simulator.h"
#include "systems/framework/diagram_builder.h"

namespace marlo::systems {
namespace {

// A 1 kHz block that filters its input into its discrete state: the shape
// of an estimator or controller stage.
class Stage : public LeafSystem {
 public:
  Stage(std::string name, int size) : LeafSystem(std::move(name)) {
    DeclareVectorInputPort("u", size);
    DeclareDiscreteState(Eigen::VectorXd::Zero(size));
    DeclareVectorOutputPort(
        "y", size, [](const Context& c, Eigen::VectorXd* y) { *y = c.get_discrete_state(0); },
        DirectFeedthrough::None());
    DeclarePeriodicDiscreteUpdateEvent(0.001, 0, [this](const Context& c, DiscreteValues* next) {
      next->get_mutable_vector(0) = 0.9 * c.get_discrete_state(0) +
                                    0.1 * get_input_port(0).Eval(c) +
                                    Eigen::VectorXd::Constant(c.get_discrete_state(0).size(), 0.01);
    });
  }
};

std::unique_ptr<Diagram> TenBlockChain(int size) {
  DiagramBuilder builder("chain");
  std::vector<Stage*> stages;
  for (int i = 0; i < 10; ++i)
    stages.push_back(builder.AddSystem<Stage>("stage" + std::to_string(i), size));
  for (int i = 0; i < 10; ++i)
    builder.Connect(stages[i]->get_output_port(0), stages[(i + 1) % 10]->get_input_port(0));
  return builder.Build();
}

void BM_TenBlockDiscreteDiagramTick(benchmark::State& state) {
  auto diagram = TenBlockChain(static_cast<int>(state.range(0)));
  Simulator simulator(*diagram);
  simulator.Initialize();
  double t = 0;
  for (auto _ : state) {
    t += 0.001;
    simulator.AdvanceTo(t);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["per_block_tick"] = benchmark::Counter(
      10.0 * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::OneK::kIs1000);
}
BENCHMARK(BM_TenBlockDiscreteDiagramTick)->Arg(1)->Arg(10)->Unit(benchmark::kMicrosecond);

// Ten coupled oscillators: 20 continuous states.
class Oscillators : public LeafSystem {
 public:
  Oscillators() : LeafSystem("oscillators") {
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(20);
    x0[0] = 1;
    DeclareContinuousState(x0);
  }

 private:
  void DoCalcTimeDerivatives(const Context& c, Eigen::VectorXd* xdot) const override {
    const Eigen::VectorXd& x = c.get_continuous_state();
    for (int i = 0; i < 10; ++i) {
      const double left = i > 0 ? x[2 * (i - 1)] : 0, right = i < 9 ? x[2 * (i + 1)] : 0;
      (*xdot)[2 * i] = x[2 * i + 1];
      (*xdot)[2 * i + 1] = -40 * x[2 * i] + 10 * (left + right - 2 * x[2 * i]) - 0.1 * x[2 * i + 1];
    }
  }
};

void BM_AdvanceTo10sContinuous20States(benchmark::State& state) {
  Oscillators system;
  for (auto _ : state) {
    Simulator simulator(system);
    if (state.range(0) == 0) {
      simulator.set_integrator(std::make_unique<RungeKutta4Integrator>(1e-3));
    } else {
      simulator.set_integrator(std::make_unique<DormandPrince45Integrator>(1e-6, 0.05));
    }
    simulator.AdvanceTo(10.0);
    state.counters["integrator_steps"] =
        static_cast<double>(simulator.statistics().integrator_steps);
  }
}
BENCHMARK(BM_AdvanceTo10sContinuous20States)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace marlo::systems
