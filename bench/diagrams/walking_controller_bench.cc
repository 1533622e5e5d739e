// The walking controller diagram's cost per 1 kHz tick, without the plant:
// sensor messages recorded from a simulated walk are replayed into the
// controller diagram alone, one per tick; p50 and p99 of the tick time are
// reported as counters (us).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "diagrams/walking_controller.h"
#include "diagrams/walking_simulation.h"
#include "systems/analysis/simulator.h"

namespace marlo::diagrams {
namespace {

const std::filesystem::path kModels = std::filesystem::path(MARLO_SOURCE_DIR) / "models";

WalkingControllerConfig ControllerConfig(bool planar) {
  WalkingControllerConfig config;
  config.planar = planar;
  config.urdf = kModels / "marlo/marlo.urdf";
  config.policy = kModels / "gaits/train_periodic.jsonl";
  return config;
}

std::vector<systems::MarloSensorMessage> RecordWalk(double seconds, bool planar) {
  WalkingSimulationConfig config;
  config.controller = ControllerConfig(planar);
  config.plant.planar = planar;
  config.speed_profile = {{0.0, 0.8}};
  WalkingSimulation sim = MakeWalkingSimulation(config);
  systems::Simulator simulator(*sim.diagram, sim.CreateInitialContext());
  std::vector<systems::MarloSensorMessage> messages;
  for (int k = 1; k <= static_cast<int>(seconds * 1000); ++k) {
    simulator.AdvanceTo(k * 1e-3);
    const auto& plant_context =
        sim.diagram->GetSubsystemContext(*sim.plant, simulator.get_context());
    messages.push_back(
        sim.plant->sensors_output().Eval<systems::MarloSensorMessage>(plant_context));
  }
  return messages;
}

void BM_WalkingControllerTick(benchmark::State& state) {
  // range(0): 1 the planar controller on a planar walk, 0 the 3D controller
  // (lateral foot placement and heading) on a 3D walk.
  const bool planar = state.range(0) != 0;
  const std::vector<systems::MarloSensorMessage> messages = RecordWalk(2.0, planar);
  auto controller = MakeWalkingController(ControllerConfig(planar));
  systems::Simulator simulator(*controller);
  systems::Context& context = simulator.get_mutable_context();
  controller->GetInputPort("command").FixValue(&context, systems::OperatorCommand{0.8, false});
  std::vector<double> ticks;
  ticks.reserve(1 << 20);
  std::size_t i = 0;
  double t = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    controller->GetInputPort("sensors").FixValue(&simulator.get_mutable_context(),
                                                 messages[i++ % messages.size()]);
    t += 1e-3;
    simulator.AdvanceTo(t);
    benchmark::DoNotOptimize(
        controller->GetOutputPort("motor_torque").Eval(simulator.get_context()).data());
    ticks.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count());
  }
  std::sort(ticks.begin(), ticks.end());
  state.counters["p50_us"] = ticks[ticks.size() / 2];
  state.counters["p99_us"] = ticks[ticks.size() * 99 / 100];
}
BENCHMARK(BM_WalkingControllerTick)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

}  // namespace
}  // namespace marlo::diagrams

BENCHMARK_MAIN();
