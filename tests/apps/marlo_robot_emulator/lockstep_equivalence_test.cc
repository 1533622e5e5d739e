// The key test of the hardware path: the walking controller driving the
// emulator over localhost UDP in lock-step mode walks exactly as the
// in-process simulation (same plant, same controller, no network) does.
#include <gtest/gtest.h>

#include <bit>
#include <thread>

#include "apps/marlo_robot_emulator/robot_emulator.h"
#include "apps/marlo_sim/scenario.h"
#include "diagrams/hardware_diagram.h"
#include "diagrams/walking_simulation.h"
#include "systems/analysis/simulator.h"
#include "systems/controllers/gait_supervisor.h"

namespace marlo::emulator {
namespace {

constexpr double kDuration = 2.0;  // s of walking at 0.8 m/s

bool SameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

int Column(const std::vector<std::string>& columns, const std::string& name) {
  return static_cast<int>(std::find(columns.begin(), columns.end(), name) - columns.begin());
}

TEST(LockStepEquivalenceTest, HardwareDiagramAgainstTheEmulatorIsTheSimulationBitForBit) {
  const sim::Scenario scenario =
      sim::LoadScenario(MARLO_SOURCE_DIR "/models/scenarios/planar_walk_0.8.yaml");
  const diagrams::WalkingSimulationConfig config = sim::ToWalkingSimulationConfig(scenario);

  // In process: plant + controller.
  diagrams::WalkingSimulation simulation = diagrams::MakeWalkingSimulation(config);
  systems::Simulator in_process(*simulation.diagram, simulation.CreateInitialContext());
  in_process.Initialize();
  in_process.AdvanceTo(kDuration);
  const systems::VectorLog sim_log = simulation.log->GetLog(
      simulation.diagram->GetSubsystemContext(*simulation.log, in_process.get_context()));
  const auto sim_truth = simulation.diagram->GetOutputPort("ground_truth")
                             .Eval<plants::MarloGroundTruth>(in_process.get_context());

  // Over UDP: the emulator in a thread, the hardware diagram in lock-step.
  RobotEmulatorOptions emulator_options;
  emulator_options.bind = "127.0.0.1:0";
  emulator_options.initial_speed = scenario.initial_speed;
  RobotEmulator emulator(config, emulator_options);
  std::atomic<bool> stop{false};
  std::thread serving([&] { emulator.Serve(stop); });
  diagrams::HardwareDiagramConfig hw_config;
  hw_config.controller = config.controller;
  hw_config.speed_profile = config.speed_profile;
  hw_config.log_period = config.log_period;
  hw_config.hardware.robot = emulator.address().ToString();
  hw_config.hardware.local = "127.0.0.1:0";
  hw_config.hardware.clock = systems::HardwareClock::kLockStep;
  hw_config.hardware.period = config.controller.period;
  diagrams::HardwareDiagram hw = diagrams::MakeHardwareDiagram(hw_config);
  systems::Simulator over_udp(*hw.diagram);
  try {
    over_udp.Initialize();
    over_udp.AdvanceTo(kDuration);
  } catch (...) {
    stop = true;
    serving.join();
    throw;
  }
  stop = true;
  serving.join();
  const systems::VectorLog hw_log =
      hw.log->GetLog(hw.diagram->GetSubsystemContext(*hw.log, over_udp.get_context()));
  const auto status = hw.diagram->GetOutputPort("hardware_status")
                          .Eval<systems::HardwareStatus>(over_udp.get_context());

  // The link was clean: every command answered once, nothing lost.
  const long ticks = std::lround(kDuration / config.controller.period) - 1;  // updates before 2 s
  EXPECT_EQ(emulator.statistics().commands_applied, static_cast<std::uint64_t>(ticks));
  EXPECT_EQ(emulator.statistics().resends_answered, 0u);
  EXPECT_EQ(emulator.statistics().malformed, 0u);
  EXPECT_EQ(status.commands_sent, static_cast<std::uint64_t>(ticks) + 1);  // + connect request
  EXPECT_EQ(status.malformed + status.out_of_order + status.dropped + status.foreign, 0u);
  EXPECT_EQ(status.saturated_commands, 0u);  // the tracker stays within the motor limits

  // It walked: several steps, forward.
  const std::vector<std::string> columns = diagrams::WalkingLogColumns();
  const auto& supervisor = hw.diagram->GetOutputPort("supervisor_status")
                               .Eval<systems::SupervisorStatus>(over_udp.get_context());
  EXPECT_EQ(supervisor.mode, systems::ControllerMode::kWalk) << supervisor.reason;
  EXPECT_GE(supervisor.step_index, 4);
  EXPECT_GT(sim_truth.pose.torso_position.x(), 1.0);

  // The controller's side of the logs, row by row, bit for bit: torques,
  // the estimate, the gait bookkeeping and the command.
  ASSERT_EQ(hw_log.size(), sim_log.size());
  std::vector<std::string> compared;
  for (auto name : systems::kMotorNames) compared.push_back("tau_" + std::string(name));
  for (const char* name : {"theta", "dtheta", "phase", "stance", "step", "v_cmd", "v_measured"}) {
    compared.push_back(name);
  }
  int mismatches = 0;
  for (std::size_t r = 0; r < sim_log.size(); ++r) {
    ASSERT_TRUE(SameBits(hw_log.times[r], sim_log.times[r])) << "row " << r;
    for (const std::string& name : compared) {
      const int c = Column(columns, name);
      if (!SameBits(hw_log.values[r][c], sim_log.values[r][c]) && ++mismatches <= 5) {
        ADD_FAILURE() << name << " at t = " << sim_log.times[r] << ": over UDP "
                      << hw_log.values[r][c] << ", in process " << sim_log.values[r][c];
      }
    }
  }
  EXPECT_EQ(mismatches, 0);

  // The robot's side: the emulator's plant ends in the simulation's state.
  const plants::MarloGroundTruth robot = emulator.ground_truth();
  EXPECT_TRUE(SameBits(robot.time, sim_truth.time)) << robot.time << " vs " << sim_truth.time;
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(SameBits(robot.pose.torso_position[k], sim_truth.pose.torso_position[k])) << k;
    EXPECT_TRUE(
        SameBits(robot.pose.torso_linear_velocity[k], sim_truth.pose.torso_linear_velocity[k]))
        << k;
  }
  EXPECT_TRUE(SameBits(robot.pose.torso_orientation.w(), sim_truth.pose.torso_orientation.w()));
  EXPECT_TRUE(SameBits(robot.pose.torso_orientation.y(), sim_truth.pose.torso_orientation.y()));
  for (int m = 0; m < systems::kNumMotors; ++m) {
    EXPECT_TRUE(SameBits(robot.pose.motor_angle[m], sim_truth.pose.motor_angle[m])) << m;
    EXPECT_TRUE(SameBits(robot.pose.motor_rate[m], sim_truth.pose.motor_rate[m])) << m;
  }
  EXPECT_TRUE(SameBits(robot.total_energy, sim_truth.total_energy));
}

}  // namespace
}  // namespace marlo::emulator
