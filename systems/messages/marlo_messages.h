#pragma once
// The messages that cross the boundary between the robot (or the simulated
// plant) and the controller diagram. The Simbody plant and the hardware I/O
// block both produce MarloSensorMessage and consume motor torques in the same
// units and order, so the controller diagram cannot tell them apart.
//
// Motor order, used everywhere a 6-vector of motor quantities appears:
//   0 right motor A (shin), 1 right motor B (thigh), 2 right hip abduction,
//   3 left motor A,         4 left motor B,          5 left hip abduction.
// Angles are joint-side (after the gearbox), in rad, relative to the torso;
// torques are motor-side (before the gearbox), in N m.

#include <array>
#include <cstdint>
#include <string_view>

namespace marlo::systems {

inline constexpr int kNumMotors = 6;
enum MotorIndex : int {
  kRightMotorA = 0,
  kRightMotorB = 1,
  kRightHip = 2,
  kLeftMotorA = 3,
  kLeftMotorB = 4,
  kLeftHip = 5,
};
inline constexpr std::array<std::string_view, kNumMotors> kMotorNames = {
    "right_motor_a", "right_motor_b", "right_hip", "left_motor_a", "left_motor_b", "left_hip"};

enum LegIndex : int { kRightLeg = 0, kLeftLeg = 1 };

struct MarloSensorMessage {
  std::uint64_t sequence = 0;                       // increments by one per message
  double time = 0;                                  // s, the sender's clock
  std::array<double, kNumMotors> motor_position{};  // rad, joint side
  std::array<double, kNumMotors> motor_velocity{};  // rad/s, joint side
  // IMU on the torso: orientation of the torso in the world as a unit
  // quaternion (w, x, y, z); angular rate and specific force (acceleration
  // minus gravity) in the torso frame.
  std::array<double, 4> imu_orientation{1, 0, 0, 0};
  std::array<double, 3> imu_angular_velocity{};     // rad/s
  std::array<double, 3> imu_linear_acceleration{};  // m/s^2
  // Axial leg force estimate per leg (N, compression positive): what the
  // robot's series-spring deflection measures; touchdown is detected from it.
  std::array<double, 2> leg_force{};
};

// What the operator (a joystick, a scenario's speed profile) asks of the
// walking controller.
struct OperatorCommand {
  double target_speed = 0;  // m/s, forward positive
  bool stop = false;        // true: stop walking and go to the safe mode (joint damping)
  // rad, the torso yaw to hold, counted from the yaw at the controller's
  // first sensor message (ControlState::torso_yaw). The 3D controller steers
  // towards it; the planar one ignores it.
  double target_heading = 0;
};

}  // namespace marlo::systems
