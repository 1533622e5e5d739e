#pragma once
// RobotEmulator: the simulated MARLO (plants/simbody/marlo_plant.h, with the
// scenario's terrain and pushes) behind the robot's side of the UDP protocol
// (systems/hardware/marlo_packet.h), so the hardware diagram runs end to end
// with no robot. What `marlo-robot-emulator` serves.
//
//   controller --command packets--> [ UdpSocket ] --> torque --> [ MarloPlant + pushes ]
//   controller <--sensor packets--- [ UdpSocket ] <-- sensors ------------+
//
// Lock-step: each new command advances the plant one period with the
// command's torques (as the simulation's plant update does: the same
// event times, so the same trajectory) and is answered with the sensor
// packet of the new state. A command whose sequence was already applied is
// a re-send: it is answered again without advancing. The connect request
// (sequence 0) is answered with the present state and restarts the
// command numbering.
// Real time: a connect request is answered at once (no step) and starts
// the stream: from then on (or from a first command), the plant advances
// one period per wall-clock period with the newest command received
// (damping until the first), and every period's sensor packet goes to the
// controller heard last. With no command for `watchdog_timeout` the robot
// damps its joints.
// Sensor packets are numbered +1 per packet (a connect reply and a
// re-send's answer too), from 1.
// Modes (CommandMode): run applies the torques; damping applies
// -damping x joint rate (motor side, clamped at the motor's limit), from
// the plant's own encoders; estop applies zero torque.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "diagrams/walking_simulation.h"
#include "plants/simbody/marlo_multibody.h"
#include "systems/analysis/simulator.h"
#include "systems/hardware/marlo_packet.h"
#include "systems/hardware/udp_socket.h"

namespace marlo::emulator {

struct RobotEmulatorOptions {
  std::string bind = "127.0.0.1:7700";  // HOST:PORT; port 0 picks a free one
  bool lockstep = true;
  double damping = 0.5;            // motor-side N m per joint-side rad/s (HzdTracker's safe mode)
  double watchdog_timeout = 0.05;  // s, real time: no command -> damping
  double initial_speed = 0;        // m/s added to the initial forward velocity
};

struct RobotEmulatorStatistics {
  std::uint64_t commands_applied = 0;
  std::uint64_t resends_answered = 0;
  std::uint64_t connects = 0;
  std::uint64_t malformed = 0;
  std::uint64_t ignored = 0;  // older than the last applied
  std::uint64_t sensor_packets_sent = 0;
  std::string last_error;
};

class RobotEmulator {
 public:
  // The plant, terrain, pushes and initial pose of `config` (the controller
  // part is unused but for the URDF and the initial-state gait library).
  RobotEmulator(const diagrams::WalkingSimulationConfig& config,
                const RobotEmulatorOptions& options);
  ~RobotEmulator();

  // Where the emulator listens (with the port chosen when bind's was 0).
  const systems::UdpAddress& address() const { return socket_.local_address(); }

  // Serves until `stop` is set (looked at every 10 ms at least) or, when
  // max_time > 0, the robot's clock reaches max_time.
  void Serve(const std::atomic<bool>& stop, double max_time = 0);

  double time() const;
  plants::MarloGroundTruth ground_truth() const;
  const RobotEmulatorStatistics& statistics() const { return stats_; }

 private:
  void ServeLockStep(const std::atomic<bool>& stop, double max_time);
  void ServeRealTime(const std::atomic<bool>& stop, double max_time);
  // Advances the plant one period under `command` (its mode decides the torque).
  void Step(const systems::CommandPacket& command);
  void SendSensors(const systems::UdpAddress& to);

  RobotEmulatorOptions options_;
  double period_ = 1e-3;
  std::unique_ptr<systems::Diagram> diagram_;
  const plants::MarloPlant* plant_ = nullptr;
  std::unique_ptr<systems::Simulator> simulator_;
  systems::UdpSocket socket_;
  std::uint64_t ticks_ = 0;
  std::uint64_t last_applied_ = 0;
  RobotEmulatorStatistics stats_;
};

}  // namespace marlo::emulator
