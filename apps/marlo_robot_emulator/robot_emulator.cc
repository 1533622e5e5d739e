#include "apps/marlo_robot_emulator/robot_emulator.h"

#include <chrono>
#include <optional>
#include <stdexcept>
#include <thread>

#include "plants/model/urdf_loader.h"
#include "plants/simbody/marlo_plant.h"
#include "systems/framework/diagram_builder.h"
#include "systems/primitives/push_disturbance.h"

namespace marlo::emulator {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kStopPoll = std::chrono::milliseconds(10);

// The instants of the walking simulation's clock, kept so the emulated plant
// integrates over the simulation's very intervals. A simulator steps to the
// earliest due event and evaluates every event due within its tolerance at
// that time; periodic event times are offset + k x period. The plant's update
// k is due at period + (k - 1) x period, which rounding can put one ulp after
// the controller's and the log's k x period: in the simulation the plant then
// advances to the earlier value. This block has those events (and does
// nothing at them), so the emulator's context times are the same.
class SimulationClock final : public systems::LeafSystem {
 public:
  SimulationClock(double control_period, double log_period) : LeafSystem("simulation_clock") {
    DeclarePeriodicPublishEvent(control_period, 0, [](const systems::Context&) {});
    DeclarePeriodicPublishEvent(log_period, 0, [](const systems::Context&) {});
  }
};

}  // namespace

RobotEmulator::RobotEmulator(const diagrams::WalkingSimulationConfig& config,
                             const RobotEmulatorOptions& options)
    : options_(options),
      socket_(systems::UdpAddress::Parse(options.bind, "RobotEmulatorOptions.bind")) {
  using namespace systems;
  if (!(options.damping >= 0)) {
    throw std::invalid_argument("RobotEmulatorOptions.damping must be >= 0, got " +
                                std::to_string(options.damping));
  }
  if (!(options.watchdog_timeout > 0)) {
    throw std::invalid_argument("RobotEmulatorOptions.watchdog_timeout must be > 0, got " +
                                std::to_string(options.watchdog_timeout));
  }
  // The plant side of the walking simulation (walking_simulation.cc): the
  // same plant options, terrain and pushes, its torque an exported input.
  const plants::RobotDescription robot = plants::LoadRobotDescription(config.controller.urdf);
  plants::MarloPlantOptions plant_options = config.plant;
  plant_options.planar = config.controller.planar;
  period_ = plant_options.period;
  DiagramBuilder builder("robot_emulator");
  auto* plant =
      builder.AddSystem<plants::MarloPlant>(robot, config.terrain, plant_options, "plant");
  std::vector<PushEvent> pushes;
  for (const diagrams::Push& push : config.pushes) {
    pushes.push_back({push.start, push.duration, push.force});
  }
  auto* disturbance = builder.AddSystem<PushDisturbance>("push", pushes);
  builder.Connect(disturbance->force_output(), plant->external_force_input());
  builder.AddSystem<SimulationClock>(config.controller.period, config.log_period);
  builder.ExportInput(plant->motor_torque_input(), "motor_torque");
  builder.ExportOutput(plant->sensors_output(), "sensors");
  builder.ExportOutput(plant->ground_truth_output(), "ground_truth");
  plant_ = plant;
  diagram_ = builder.Build();

  plants::MarloPose pose = diagrams::InitialWalkingPose(config);
  pose.torso_linear_velocity.x() += options.initial_speed;
  auto context = diagram_->CreateDefaultContext();
  plant_->SetPose(&diagram_->GetMutableSubsystemContext(*plant_, context.get()), pose);
  diagram_->get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Zero(kNumMotors));
  simulator_ = std::make_unique<Simulator>(*diagram_, std::move(context));
  simulator_->Initialize();
}

RobotEmulator::~RobotEmulator() = default;

double RobotEmulator::time() const { return static_cast<double>(ticks_) * period_; }

plants::MarloGroundTruth RobotEmulator::ground_truth() const {
  return diagram_->GetOutputPort("ground_truth")
      .Eval<plants::MarloGroundTruth>(simulator_->get_context());
}

void RobotEmulator::Step(const systems::CommandPacket& command) {
  using namespace systems;
  Eigen::VectorXd torque = Eigen::VectorXd::Zero(kNumMotors);
  if (command.mode == CommandMode::kRun) {
    for (int m = 0; m < kNumMotors; ++m) torque[m] = command.motor_torque[m];
  } else if (command.mode == CommandMode::kDamping) {
    // On the robot's own encoders, fresh whatever the link does; the plant
    // saturates at each motor's limit.
    const auto& sensors =
        diagram_->GetOutputPort("sensors").Eval<MarloSensorMessage>(simulator_->get_context());
    for (int m = 0; m < kNumMotors; ++m) torque[m] = -options_.damping * sensors.motor_velocity[m];
  }
  diagram_->get_input_port(0).FixValue(&simulator_->get_mutable_context(), torque);
  // The plant's update k is due at k x period (its event times, as in the
  // simulation); advancing to half a period past it runs exactly that one.
  ++ticks_;
  simulator_->AdvanceTo((static_cast<double>(ticks_) + 0.5) * period_);
}

void RobotEmulator::SendSensors(const systems::UdpAddress& to) {
  systems::SensorPacket packet;
  packet.message = diagram_->GetOutputPort("sensors").Eval<systems::MarloSensorMessage>(
      simulator_->get_context());
  packet.command_sequence = last_applied_;
  // +1 per sensor packet (docs/hardware.md), whatever the plant stepped: a
  // connect reply and a re-send's answer are packets of their own.
  packet.message.sequence = ++stats_.sensor_packets_sent;
  socket_.SendTo(systems::EncodeSensorPacket(packet), to);
}

void RobotEmulator::Serve(const std::atomic<bool>& stop, double max_time) {
  if (options_.lockstep) {
    ServeLockStep(stop, max_time);
  } else {
    ServeRealTime(stop, max_time);
  }
}

void RobotEmulator::ServeLockStep(const std::atomic<bool>& stop, double max_time) {
  using namespace systems;
  while (!stop.load() && !(max_time > 0 && time() >= max_time - 0.5 * period_)) {
    auto datagram = socket_.Receive(kStopPoll);
    if (!datagram) continue;
    Decoded<CommandPacket> decoded = DecodeCommandPacket(datagram->bytes);
    if (!decoded.ok()) {
      ++stats_.malformed;
      stats_.last_error = decoded.error;
      continue;
    }
    const CommandPacket& command = decoded.packet;
    if (command.sequence == 0) {
      ++stats_.connects;
      last_applied_ = 0;
    } else if (command.sequence == last_applied_) {
      ++stats_.resends_answered;
    } else if (command.sequence < last_applied_) {
      ++stats_.ignored;
      continue;
    } else {
      Step(command);
      last_applied_ = command.sequence;
      ++stats_.commands_applied;
    }
    SendSensors(datagram->from);
  }
}

void RobotEmulator::ServeRealTime(const std::atomic<bool>& stop, double max_time) {
  using namespace systems;
  std::optional<UdpAddress> controller;
  bool started = false;  // the robot's clock runs from the connect request on
  CommandPacket held;    // damping until the first command
  auto last_command = Clock::now();
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_));
  auto next_tick = Clock::now() + period;
  while (!stop.load() && !(max_time > 0 && time() >= max_time - 0.5 * period_)) {
    // Take every command that has arrived; the newest sequence wins. Until
    // the connect request (or a first command), wait for one.
    const std::chrono::microseconds wait = started ? std::chrono::microseconds(0) : kStopPoll;
    for (auto datagram = socket_.Receive(wait); datagram;
         datagram = socket_.Receive(std::chrono::microseconds(0))) {
      Decoded<CommandPacket> decoded = DecodeCommandPacket(datagram->bytes);
      if (!decoded.ok()) {
        ++stats_.malformed;
        stats_.last_error = decoded.error;
        continue;
      }
      if (decoded.packet.sequence == 0) {
        // A connect request is answered at once with the present state,
        // as in lock-step, and the stream starts: to the last controller heard.
        ++stats_.connects;
        last_applied_ = 0;
        SendSensors(datagram->from);
        controller = datagram->from;
        held = CommandPacket{};  // damping until its first command
        last_command = Clock::now();
        if (!started) next_tick = Clock::now() + period;
        started = true;
      } else if (decoded.packet.sequence > last_applied_) {
        held = decoded.packet;
        last_applied_ = held.sequence;
        ++stats_.commands_applied;
        last_command = Clock::now();
        controller = datagram->from;
        started = true;
      } else {
        ++stats_.ignored;
      }
    }
    if (!started) {
      next_tick = Clock::now() + period;
      continue;
    }
    CommandPacket applied = held;
    if (std::chrono::duration<double>(Clock::now() - last_command).count() >
        options_.watchdog_timeout) {
      applied.mode = CommandMode::kDamping;
    }
    std::this_thread::sleep_until(next_tick);
    next_tick += period;
    Step(applied);
    SendSensors(*controller);
  }
}

}  // namespace marlo::emulator
