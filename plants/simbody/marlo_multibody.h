#pragma once
// MarloMultibody: the simulated MARLO, 3D or planar, on a terrain. The engine
// behind the MarloPlant block; usable on its own (tests, benchmarks, the
// robot emulator). It computes the plant on MarloPlantOptions::engine's
// dynamics: the joint-space engine (plants/tree, default) or Simbody, behind
// a pimpl either way; both agree to rounding (docs/plant.md).
//
//   MarloMultibody robot(description, terrain, options);
//   robot.SetPose(MarloMultibody::StandingPose(robot, 0.9));
//   for (...) {
//     robot.Advance(1e-3, motor_torque, push);   // held inputs over 1 ms
//     MarloSensorMessage m = robot.Sensors();     // what the robot would send
//   }
//
// Motor order and units are those of systems/messages/marlo_messages.h:
// torques motor-side (saturated at each actuator's motor_torque_limit, then
// multiplied by its gear ratio), angles joint-side. In the planar plant the
// hip abductions are welded at zero; their torques are ignored and their
// angles read zero.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>

#include "plants/model/robot_description.h"
#include "plants/simbody/marlo_plant_options.h"
#include "systems/messages/marlo_messages.h"

namespace marlo::plants {

// plants/terrain/terrain.h is C++20 and this header must stay C++17 (the
// Simbody side includes it: plants/simbody/CMakeLists.txt).
class Terrain;
namespace simbody_internal {
struct TerrainSurface;
}

// The robot's configuration and rates, in the message's motor order.
struct MarloPose {
  // Torso frame (origin at the midpoint of the hip hinges) in the world.
  Eigen::Vector3d torso_position{0, 0, 1};
  Eigen::Quaterniond torso_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d torso_linear_velocity = Eigen::Vector3d::Zero();   // origin, world axes
  Eigen::Vector3d torso_angular_velocity = Eigen::Vector3d::Zero();  // world axes
  std::array<double, systems::kNumMotors> motor_angle{};             // rad, joint side
  std::array<double, systems::kNumMotors> motor_rate{};              // rad/s
};

// Everything a test or a log wants to know and no sensor measures.
struct MarloGroundTruth {
  double time = 0;
  MarloPose pose;                                                          // torso and motors
  Eigen::Vector3d torso_angular_velocity_local = Eigen::Vector3d::Zero();  // torso axes
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();
  Eigen::Vector3d center_of_mass_velocity = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 2> hip_hinge_position{};  // motor A/B hinge points, [LegIndex]
  std::array<Eigen::Vector3d, 2> foot_position{};       // sphere centres, [LegIndex]
  std::array<Eigen::Vector3d, 2> foot_velocity{};
  std::array<Eigen::Vector3d, 2> foot_contact_force{};  // terrain on foot, world, N
  // The contact's spin friction on the foot, world, N m (along the normal).
  std::array<Eigen::Vector3d, 2> foot_contact_torque{};
  std::array<bool, 2> foot_in_contact{};
  std::array<double, 2> foot_penetration{};  // m, > 0 when in contact
  double kinetic_energy = 0;
  double potential_energy = 0;  // gravity + joint stops + contact springs
  double total_energy = 0;
  double loop_constraint_error = 0;  // m, largest four-bar closure error
  double total_mass = 0;
};

// A copyable value with the whole simulation state (the engine's state with
// the contact anchors and held inputs, the message counter): what a Context
// holds as abstract state. Copies are deep.
class MarloPlantState {
 public:
  MarloPlantState();
  ~MarloPlantState();
  MarloPlantState(const MarloPlantState& other);
  MarloPlantState& operator=(const MarloPlantState& other);
  MarloPlantState(MarloPlantState&&) noexcept;
  MarloPlantState& operator=(MarloPlantState&&) noexcept;

  bool empty() const;
  double time() const;
  // Distinguishes states: a new value on every Advance or SetPose, kept by
  // copies. The plant block uses it to skip reloading its own latest state.
  std::uint64_t revision() const;

 private:
  friend class MarloMultibody;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Counters since construction, to see where the time goes.
struct MarloPlantStatistics {
  long advances = 0;
  long integrator_steps = 0;
  long realizations = 0;
  long projections = 0;
  long state_loads = 0;
};

class MarloMultibody {
 public:
  // Throws std::invalid_argument (bad options, a description that is not
  // MARLO's shape, a terrain the contact model cannot represent).
  MarloMultibody(const RobotDescription& robot, const Terrain& terrain,
                 const MarloPlantOptions& options = {});
  // The same, with the terrain already adapted (plants/simbody only).
  MarloMultibody(const RobotDescription& robot, std::shared_ptr<const Terrain> terrain,
                 std::shared_ptr<const simbody_internal::TerrainSurface> surface,
                 const MarloPlantOptions& options);
  ~MarloMultibody();
  MarloMultibody(const MarloMultibody&) = delete;
  MarloMultibody& operator=(const MarloMultibody&) = delete;

  const MarloPlantOptions& options() const;
  const RobotDescription& description() const;
  const Terrain& terrain() const;

  // Torso upright above (x, y), both legs straight down (q_A = -q_B) with
  // the given leg length, hips at zero, at rest; the torso height puts the
  // lower foot's sphere `foot_sink` m into the terrain.
  MarloPose StandingPose(double leg_length, double x = 0, double y = 0,
                         double foot_sink = 0.0) const;

  // Sets the configuration with the loops closed in closed form (dependent
  // hinges from the motor angles) and the time; resets the contact anchors.
  // In the planar plant roll, yaw, lateral position and velocity and the hip
  // angles must be zero (within 1e-12) or it throws std::invalid_argument.
  void SetPose(const MarloPose& pose, double time = 0);

  // Advances by `dt` (> 0, normally the period) with the motor torques
  // (motor side, N m) and the push at the torso link's centre of mass (world, N)
  // held. Throws std::invalid_argument on a non-finite input, naming it.
  void Advance(double dt, const std::array<double, systems::kNumMotors>& motor_torque,
               const Eigen::Vector3d& push_force = Eigen::Vector3d::Zero());

  double time() const;
  systems::MarloSensorMessage Sensors() const;
  MarloGroundTruth GroundTruth() const;
  // Torques applied over the last Advance after saturation (motor side).
  std::array<double, systems::kNumMotors> AppliedMotorTorque() const;

  MarloPlantState GetState() const;
  // Loads a state from GetState() of a plant built with the same description
  // and options; throws std::invalid_argument for an empty state.
  void SetState(const MarloPlantState& state);
  // Whether the plant's current state is `state` (same revision).
  bool HoldsState(const MarloPlantState& state) const;

  MarloPlantStatistics statistics() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace marlo::plants
