#pragma once
// The UDP wire protocol between the walking controller (systems/hardware/
// marlo_hardware_io.h) and the robot (or the robot emulator,
// apps/marlo_robot_emulator). One datagram is one packet:
//
//   offset  size  field            (every integer and double little-endian)
//        0     4  magic            0x4F4C524D, the bytes "MRLO"
//        4     2  version          kProtocolVersion
//        6     2  type             1 sensor (robot -> controller), 2 command (controller -> robot)
//        8     4  payload_length   bytes after the header: 216 sensor, 72 command
//       12     4  payload_crc32    CRC-32 (IEEE 802.3, zlib's crc32) of the payload
//       16     -  payload
//
// Sensor payload (every field of MarloSensorMessage, plus the command the
// robot had last applied when it sampled):
//        0     8  sequence                  u64, +1 per sensor packet
//        8     8  command_sequence          u64, the newest command applied (0: none yet)
//       16     8  time                      f64, s, the robot's clock
//       24    48  motor_position[6]         f64, rad, joint side
//       72    48  motor_velocity[6]         f64, rad/s, joint side
//      120    32  imu_orientation[4]        f64, w x y z
//      152    24  imu_angular_velocity[3]   f64, rad/s, torso frame
//      176    24  imu_linear_acceleration[3] f64, m/s^2, torso frame
//      200    16  leg_force[2]              f64, N, right then left
//
// Command payload:
//        0     8  sequence          u64, +1 per command; 0 is the connect request
//        8     8  sensor_sequence   u64, the newest sensor packet the controller had
//       16     4  mode              u32, 0 run, 1 damping, 2 estop
//       20     4  reserved          u32, 0
//       24    48  motor_torque[6]   f64, N m, motor side, motor order of marlo_messages.h
//
// docs/hardware.md describes what the robot does with each mode and with the
// connect request. The layout is fixed, so a packet is decoded field by field
// into host order whatever the host's endianness; any change to it bumps
// kProtocolVersion.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "systems/messages/marlo_messages.h"

namespace marlo::systems {

inline constexpr std::uint32_t kPacketMagic = 0x4F4C524D;  // "MRLO" in memory order
inline constexpr std::uint16_t kProtocolVersion = 1;
inline constexpr std::size_t kPacketHeaderSize = 16;
inline constexpr std::size_t kSensorPayloadSize = 216;
inline constexpr std::size_t kCommandPayloadSize = 72;
inline constexpr std::size_t kSensorPacketSize = kPacketHeaderSize + kSensorPayloadSize;
inline constexpr std::size_t kCommandPacketSize = kPacketHeaderSize + kCommandPayloadSize;

enum class PacketType : std::uint16_t { kSensor = 1, kCommand = 2 };

// What the robot does with a command's torques.
enum class CommandMode : std::uint32_t {
  kRun = 0,      // apply motor_torque
  kDamping = 1,  // ignore motor_torque; joint damping on the robot's own encoder rates
  kEstop = 2,    // ignore motor_torque; motors off (zero torque)
};
std::string_view CommandModeName(CommandMode mode);

struct SensorPacket {
  MarloSensorMessage message;
  std::uint64_t command_sequence = 0;
};

struct CommandPacket {
  std::uint64_t sequence = 0;
  std::uint64_t sensor_sequence = 0;
  CommandMode mode = CommandMode::kDamping;
  std::array<double, kNumMotors> motor_torque{};
};

// A decoded packet, or why the bytes are not one: `error` names the field
// (e.g. "sensor packet: motor_velocity[2] is not finite (nan)").
template <class T>
struct Decoded {
  T packet{};
  std::string error;
  bool ok() const { return error.empty(); }
};

std::vector<std::uint8_t> EncodeSensorPacket(const SensorPacket& packet);
std::vector<std::uint8_t> EncodeCommandPacket(const CommandPacket& packet);
Decoded<SensorPacket> DecodeSensorPacket(std::span<const std::uint8_t> bytes);
Decoded<CommandPacket> DecodeCommandPacket(std::span<const std::uint8_t> bytes);

// CRC-32 as zlib computes it (reflected polynomial 0xEDB88320, initial and
// final XOR 0xFFFFFFFF); Crc32("123456789") == 0xCBF43926.
std::uint32_t Crc32(std::span<const std::uint8_t> bytes);

}  // namespace marlo::systems
