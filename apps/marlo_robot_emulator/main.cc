// marlo-robot-emulator: the simulated MARLO of a scenario behind the robot's
// UDP protocol (docs/hardware.md), for running marlo-hw with no robot.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>

#include "apps/marlo_robot_emulator/robot_emulator.h"
#include "apps/marlo_sim/scenario.h"

namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);
extern "C" void OnSignal(int) { g_stop.store(true); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Serves a simulated MARLO (a scenario's plant) over the robot's UDP protocol"};
  std::string scenario_file =
      (marlo::sim::DefaultModelsDir() / "scenarios" / "planar_walk_0.8.yaml").string();
  std::string bind_host = "127.0.0.1";
  int port = 7700;
  bool realtime = false;
  double max_time = 0;
  marlo::emulator::RobotEmulatorOptions options;
  app.add_option("--scenario", scenario_file, "scenario file: plant, terrain, pushes, start speed")
      ->capture_default_str();
  app.add_option("--port", port, "UDP port to serve on")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  app.add_option("--bind", bind_host, "address to serve on")->capture_default_str();
  app.add_flag("--realtime", realtime,
               "advance on the wall clock and stream sensor packets (default: lock-step)");
  app.add_option("--damping", options.damping,
                 "joint damping in damping mode, motor-side N m per rad/s")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--duration", max_time, "stop when the robot's clock reaches this (0: never)")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  try {
    const marlo::sim::Scenario scenario = marlo::sim::LoadScenario(scenario_file);
    // An IPv6 address is written [ADDRESS]:PORT.
    const bool ipv6 = bind_host.find(':') != std::string::npos && bind_host.front() != '[';
    options.bind = (ipv6 ? "[" + bind_host + "]" : bind_host) + ":" + std::to_string(port);
    options.lockstep = !realtime;
    options.initial_speed = scenario.initial_speed;
    marlo::emulator::RobotEmulator emulator(marlo::sim::ToWalkingSimulationConfig(scenario),
                                            options);
    std::cout << "marlo-robot-emulator: serving " << emulator.address().ToString() << " ("
              << (realtime ? "real time" : "lock-step") << ", scenario " << scenario.name << ")"
              << std::endl;
    emulator.Serve(g_stop, max_time);
    const auto& stats = emulator.statistics();
    const auto truth = emulator.ground_truth();
    std::cout << "marlo-robot-emulator: t = " << emulator.time() << " s, torso x "
              << truth.pose.torso_position.x() << " m, commands " << stats.commands_applied
              << ", re-sends " << stats.resends_answered << ", connects " << stats.connects
              << ", malformed " << stats.malformed
              << (stats.last_error.empty() ? "" : " (last: " + stats.last_error + ")") << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "marlo-robot-emulator: " << e.what() << "\n";
    return 1;
  }
}
