// Real-time factor (simulated seconds per CPU second of this thread) of the
// MARLO plant in the two scenarios of issue 3, for each integrator and
// contact model, with the counters that say where the time goes.
//
//   marlo_plant_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Scenarios (1 kHz joint-space PD hold on the motor angles, motor side):
//   Stand: on flat ground, torso orientation held by the torque-only fixture.
//   Push:  no fixture; 100 N forward on the torso for 0.5 s from standing.
// The benchmark also reports the largest loop-closure error over a 10 s
// run (Loop10s) and the integrator counters per simulated millisecond.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <string>

#include "plants/model/marlo_kinematics.h"
#include "plants/model/urdf_loader.h"
#include "plants/simbody/marlo_multibody.h"
#include "plants/terrain/terrain.h"

namespace marlo::plants {
namespace {

using systems::kNumMotors;

const RobotDescription& Marlo() {
  static const RobotDescription robot =
      LoadRobotDescription(std::string(MARLO_SOURCE_DIR) + "/" + kMarloUrdfRelativePath);
  return robot;
}

std::array<double, kNumMotors> Hold(const systems::MarloSensorMessage& m,
                                    const std::array<double, kNumMotors>& target) {
  std::array<double, kNumMotors> tau{};
  for (int k = 0; k < kNumMotors; ++k) {
    const bool hip = k == systems::kRightHip || k == systems::kLeftHip;
    tau[k] = (hip ? 40.0 : 60.0) * (target[k] - m.motor_position[k]) -
             (hip ? 1.0 : 2.0) * m.motor_velocity[k];
  }
  return tau;
}

double ThreadSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

enum Scenario { kStand = 0, kPush = 1 };

// Args: scenario, planar, integrator, contact model, rotors, loop model, engine.
void BM_Plant(benchmark::State& state) {
  const auto scenario = static_cast<Scenario>(state.range(0));
  MarloPlantOptions o;
  o.planar = state.range(1) != 0;
  o.integrator = static_cast<IntegratorKind>(state.range(2));
  o.contact.model = static_cast<ContactModel>(state.range(3));
  o.rotor_inertia = state.range(4) != 0;
  o.loops = static_cast<LoopClosureModel>(state.range(5));
  o.engine = static_cast<PlantEngine>(state.range(6));
  o.torso_orientation_fixture = scenario == kStand;
  MarloMultibody robot(Marlo(), Terrain::Flat(), o);
  const MarloPose pose = robot.StandingPose(0.9, 0, 0, 0.002);
  const double sim_seconds = scenario == kStand ? 1.0 : 0.5;
  const int ticks = static_cast<int>(std::round(sim_seconds / o.period));
  double cpu = 0, simulated = 0;
  long steps = 0, realizations = 0, projections = 0;
  for (auto _ : state) {
    state.PauseTiming();
    robot.SetPose(pose);
    // Settle first so the measured part is the loaded, steady case.
    for (int i = 0; i < 300; ++i) robot.Advance(o.period, Hold(robot.Sensors(), pose.motor_angle));
    const MarloPlantStatistics before = robot.statistics();
    state.ResumeTiming();
    const double start = ThreadSeconds();
    const Eigen::Vector3d push =
        scenario == kPush ? Eigen::Vector3d(100, 0, 0) : Eigen::Vector3d::Zero();
    for (int i = 0; i < ticks; ++i)
      robot.Advance(o.period, Hold(robot.Sensors(), pose.motor_angle), push);
    cpu += ThreadSeconds() - start;
    simulated += sim_seconds;
    const MarloPlantStatistics after = robot.statistics();
    steps += after.integrator_steps - before.integrator_steps;
    realizations += after.realizations - before.realizations;
    projections += after.projections - before.projections;
  }
  const double ms = simulated * 1e3;
  state.counters["rtf"] = simulated / cpu;
  state.counters["steps_per_ms"] = steps / ms;
  state.counters["realizations_per_ms"] = realizations / ms;
  state.counters["projections_per_ms"] = projections / ms;
  state.counters["us_per_realization"] = cpu * 1e6 / std::max(1L, realizations);
  state.SetLabel(std::string(scenario == kStand ? "stand" : "push") +
                 (o.planar ? " planar " : " 3D ") + ToString(o.integrator) + " " +
                 ToString(o.contact.model) + (o.rotor_inertia ? "" : " no-rotors") +
                 (o.loops == LoopClosureModel::kPointInPlane ? " point-in-plane" : "") + " " +
                 ToString(o.engine));
}

void Args(benchmark::internal::Benchmark* b) {
  for (int scenario : {kStand, kPush})
    for (int planar : {0, 1})
      for (int integ : {0, 1, 2, 3, 4, 5})
        for (int contact : {0, 1}) b->Args({scenario, planar, integ, contact, 1, 2, 0});
  // Rotor bodies' share of the cost, and point-in-plane loop closures.
  for (int planar : {0, 1}) {
    b->Args({kStand, planar, 0, 0, 0, 2, 0});
    b->Args({kStand, planar, 0, 0, 1, 0, 0});
  }
  // The joint-space engine (its fixed-step semi-explicit Euler, penalty contact).
  for (int scenario : {kStand, kPush})
    for (int planar : {0, 1}) b->Args({scenario, planar, 5, 0, 1, 2, 1});
}
BENCHMARK(BM_Plant)->Apply(Args)->Unit(benchmark::kMillisecond)->Iterations(1);

// Largest loop-closure error over 10 s of motion under sinusoidal torques.
// Args: planar, engine.
void BM_Loop10s(benchmark::State& state) {
  MarloPlantOptions o;
  o.planar = state.range(0) != 0;
  o.engine = static_cast<PlantEngine>(state.range(1));
  MarloMultibody robot(Marlo(), Terrain::Flat(), o);
  double worst = 0;
  for (auto _ : state) {
    robot.SetPose(robot.StandingPose(0.85, 0, 0, 0.002));
    for (int i = 0; i < 10000; ++i) {
      const double t = robot.time();
      const std::array<double, kNumMotors> tau = {3 * std::sin(7 * t),   -2 * std::cos(5 * t),
                                                  1.5 * std::sin(3 * t), -3 * std::sin(6 * t),
                                                  2 * std::sin(4 * t),   -1 * std::cos(2 * t)};
      robot.Advance(1e-3, tau);
      if (i % 10 == 0) worst = std::max(worst, robot.GroundTruth().loop_constraint_error);
    }
  }
  state.counters["max_loop_error_m"] = worst;
  state.SetLabel(std::string(o.planar ? "planar " : "3D ") + ToString(o.engine));
}
BENCHMARK(BM_Loop10s)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace marlo::plants

BENCHMARK_MAIN();
