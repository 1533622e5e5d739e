#include "systems/hardware/marlo_packet.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>

namespace marlo::systems {
namespace {

// Every field different, with values a text format would round: the round
// trip must be bit-exact.
SensorPacket MakeSensorPacket() {
  SensorPacket p;
  MarloSensorMessage& m = p.message;
  m.sequence = 0x0102030405060708ull;
  p.command_sequence = 0xA1B2C3D4E5F60718ull;
  m.time = 1.0 / 3.0;
  for (int i = 0; i < kNumMotors; ++i) {
    m.motor_position[i] = std::nextafter(0.1 * (i + 1), 1.0);
    m.motor_velocity[i] = -std::exp(i) / 7.0;
  }
  m.imu_orientation = {std::sqrt(0.5), -0.0, std::sqrt(0.5), 1e-310};  // -0 and a subnormal
  m.imu_angular_velocity = {1e-300, -2.5, std::numeric_limits<double>::max()};
  m.imu_linear_acceleration = {9.81, -0.1, std::numeric_limits<double>::min()};
  m.leg_force = {260.123456789, -1.0 / 9.0};
  return p;
}

bool SameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

template <std::size_t N>
void ExpectSameBits(const std::array<double, N>& a, const std::array<double, N>& b,
                    const char* field) {
  for (std::size_t i = 0; i < N; ++i) EXPECT_TRUE(SameBits(a[i], b[i])) << field << "[" << i << "]";
}

std::uint32_t ReadU32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return b[at] | (b[at + 1] << 8) | (b[at + 2] << 16) |
         (static_cast<std::uint32_t>(b[at + 3]) << 24);
}
double ReadF64(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(b[at + i]) << (8 * i);
  return std::bit_cast<double>(v);
}
void WriteU32(std::vector<std::uint8_t>* b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) (*b)[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

TEST(Crc32Test, MatchesTheStandardCheckValueAndZlib) {
  const std::string check = "123456789";
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(check.data()),
                                            check.size());
  EXPECT_EQ(Crc32(bytes), 0xCBF43926u);
  const std::vector<std::uint8_t> packet = EncodeSensorPacket(MakeSensorPacket());
  EXPECT_EQ(Crc32(packet), static_cast<std::uint32_t>(
                               ::crc32(0L, packet.data(), static_cast<uInt>(packet.size()))));
  EXPECT_EQ(Crc32({}), 0u);
}

TEST(MarloPacketTest, SensorRoundTripIsBitExact) {
  const SensorPacket in = MakeSensorPacket();
  const std::vector<std::uint8_t> bytes = EncodeSensorPacket(in);
  ASSERT_EQ(bytes.size(), kSensorPacketSize);
  ASSERT_EQ(bytes.size(), 232u);
  const Decoded<SensorPacket> out = DecodeSensorPacket(bytes);
  ASSERT_TRUE(out.ok()) << out.error;
  EXPECT_EQ(out.packet.message.sequence, in.message.sequence);
  EXPECT_EQ(out.packet.command_sequence, in.command_sequence);
  EXPECT_TRUE(SameBits(out.packet.message.time, in.message.time));
  ExpectSameBits(out.packet.message.motor_position, in.message.motor_position, "motor_position");
  ExpectSameBits(out.packet.message.motor_velocity, in.message.motor_velocity, "motor_velocity");
  ExpectSameBits(out.packet.message.imu_orientation, in.message.imu_orientation, "imu_orientation");
  ExpectSameBits(out.packet.message.imu_angular_velocity, in.message.imu_angular_velocity,
                 "imu_angular_velocity");
  ExpectSameBits(out.packet.message.imu_linear_acceleration, in.message.imu_linear_acceleration,
                 "imu_linear_acceleration");
  ExpectSameBits(out.packet.message.leg_force, in.message.leg_force, "leg_force");
  EXPECT_EQ(EncodeSensorPacket(out.packet), bytes);
}

TEST(MarloPacketTest, CommandRoundTripIsBitExact) {
  CommandPacket in;
  in.sequence = 123456789012345ull;
  in.sensor_sequence = 42;
  in.mode = CommandMode::kEstop;
  in.motor_torque = {4.999999999999999, -5.0, 1e-17, -0.0, 2.0 / 3.0, -3.0};
  const std::vector<std::uint8_t> bytes = EncodeCommandPacket(in);
  ASSERT_EQ(bytes.size(), kCommandPacketSize);
  ASSERT_EQ(bytes.size(), 88u);
  const Decoded<CommandPacket> out = DecodeCommandPacket(bytes);
  ASSERT_TRUE(out.ok()) << out.error;
  EXPECT_EQ(out.packet.sequence, in.sequence);
  EXPECT_EQ(out.packet.sensor_sequence, in.sensor_sequence);
  EXPECT_EQ(out.packet.mode, CommandMode::kEstop);
  ExpectSameBits(out.packet.motor_torque, in.motor_torque, "motor_torque");
  EXPECT_EQ(EncodeCommandPacket(out.packet), bytes);
}

// The byte offsets of docs/hardware.md and marlo_packet.h.
TEST(MarloPacketTest, LayoutIsTheDocumentedOne) {
  const SensorPacket in = MakeSensorPacket();
  const std::vector<std::uint8_t> s = EncodeSensorPacket(in);
  EXPECT_EQ(std::string(s.begin(), s.begin() + 4), "MRLO");
  EXPECT_EQ(s[4] | (s[5] << 8), kProtocolVersion);
  EXPECT_EQ(s[6] | (s[7] << 8), 1);
  EXPECT_EQ(ReadU32(s, 8), 216u);
  EXPECT_EQ(ReadU32(s, 12), Crc32(std::span(s).subspan(16)));
  EXPECT_EQ(s[16], 0x08);  // sequence, least significant byte first
  EXPECT_EQ(s[23], 0x01);
  EXPECT_EQ(s[24], 0x18);  // command_sequence
  const std::size_t p = 16;
  EXPECT_TRUE(SameBits(ReadF64(s, p + 16), in.message.time));
  EXPECT_TRUE(SameBits(ReadF64(s, p + 24 + 8 * 5), in.message.motor_position[5]));
  EXPECT_TRUE(SameBits(ReadF64(s, p + 72), in.message.motor_velocity[0]));
  EXPECT_TRUE(SameBits(ReadF64(s, p + 120 + 8 * 3), in.message.imu_orientation[3]));
  EXPECT_TRUE(SameBits(ReadF64(s, p + 152 + 8 * 2), in.message.imu_angular_velocity[2]));
  EXPECT_TRUE(SameBits(ReadF64(s, p + 176 + 8), in.message.imu_linear_acceleration[1]));
  EXPECT_TRUE(SameBits(ReadF64(s, p + 200 + 8), in.message.leg_force[1]));

  CommandPacket c;
  c.sequence = 7;
  c.sensor_sequence = 9;
  c.mode = CommandMode::kDamping;
  c.motor_torque[5] = -2.25;
  const std::vector<std::uint8_t> b = EncodeCommandPacket(c);
  EXPECT_EQ(b[6] | (b[7] << 8), 2);
  EXPECT_EQ(ReadU32(b, 8), 72u);
  EXPECT_EQ(b[16], 7);
  EXPECT_EQ(b[24], 9);
  EXPECT_EQ(ReadU32(b, 32), 1u);  // mode
  EXPECT_EQ(ReadU32(b, 36), 0u);  // reserved
  EXPECT_EQ(ReadF64(b, 16 + 24 + 8 * 5), -2.25);
}

TEST(MarloPacketTest, MalformedHeadersNameTheField) {
  const std::vector<std::uint8_t> good = EncodeSensorPacket(MakeSensorPacket());
  auto error_of = [](const std::vector<std::uint8_t>& bytes) {
    return DecodeSensorPacket(bytes).error;
  };
  EXPECT_EQ(error_of({good.begin(), good.begin() + 10}),
            "sensor packet: 10 bytes, shorter than the 16-byte header");
  EXPECT_EQ(error_of({}), "sensor packet: 0 bytes, shorter than the 16-byte header");

  auto bad = good;
  bad[0] = 'X';
  EXPECT_EQ(error_of(bad), "sensor packet: magic is 0x4F4C5258, expected 0x4F4C524D (\"MRLO\")");
  bad = good;
  bad[4] = 2;
  EXPECT_EQ(error_of(bad), "sensor packet: version is 2, this build speaks version 1");
  EXPECT_EQ(error_of(EncodeCommandPacket({})), "sensor packet: type is 2 (command), expected 1");
  bad = good;
  bad[6] = 9;
  EXPECT_EQ(error_of(bad), "sensor packet: type is 9 (unknown), expected 1");
  bad = good;
  WriteU32(&bad, 8, 215);
  EXPECT_EQ(error_of(bad), "sensor packet: payload_length is 215, expected 216");
  bad = {good.begin(), good.end() - 1};
  EXPECT_EQ(error_of(bad),
            "sensor packet: datagram is 231 bytes, header and payload_length say 232");
  bad = good;
  bad.push_back(0);
  EXPECT_EQ(error_of(bad),
            "sensor packet: datagram is 233 bytes, header and payload_length say 232");
  bad = good;
  bad[100] ^= 0x01;
  const std::string crc = error_of(bad);
  EXPECT_EQ(crc.rfind("sensor packet: payload_crc32 is 0x", 0), 0u) << crc;
  EXPECT_NE(crc.find("but the payload's CRC-32 is 0x"), std::string::npos) << crc;

  EXPECT_EQ(DecodeCommandPacket(good).error, "command packet: type is 1 (sensor), expected 2");
  EXPECT_EQ(DecodeCommandPacket({good.begin(), good.begin() + 3}).error,
            "command packet: 3 bytes, shorter than the 16-byte header");
}

// A non-finite value in any double of the sensor packet is an error naming
// that element.
TEST(MarloPacketTest, NonFiniteSensorFieldsAreNamed) {
  struct Field {
    std::string name;
    std::function<double*(MarloSensorMessage&)> at;
  };
  std::vector<Field> fields = {{"time", [](MarloSensorMessage& m) { return &m.time; }}};
  auto add = [&](const std::string& name, auto member) {
    const std::size_t n = (MarloSensorMessage{}.*member).size();
    for (std::size_t i = 0; i < n; ++i) {
      fields.push_back({name + "[" + std::to_string(i) + "]",
                        [member, i](MarloSensorMessage& m) { return &(m.*member)[i]; }});
    }
  };
  add("motor_position", &MarloSensorMessage::motor_position);
  add("motor_velocity", &MarloSensorMessage::motor_velocity);
  add("imu_orientation", &MarloSensorMessage::imu_orientation);
  add("imu_angular_velocity", &MarloSensorMessage::imu_angular_velocity);
  add("imu_linear_acceleration", &MarloSensorMessage::imu_linear_acceleration);
  add("leg_force", &MarloSensorMessage::leg_force);
  ASSERT_EQ(fields.size(), 1u + 6 + 6 + 4 + 3 + 3 + 2);
  for (const Field& field : fields) {
    for (double bad :
         {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity()}) {
      SensorPacket packet = MakeSensorPacket();
      *field.at(packet.message) = bad;
      const Decoded<SensorPacket> out = DecodeSensorPacket(EncodeSensorPacket(packet));
      EXPECT_EQ(out.error, "sensor packet: " + field.name + " is not finite (" +
                               (std::isnan(bad) ? "nan" : "inf") + ")");
    }
  }
}

TEST(MarloPacketTest, MalformedCommandFieldsAreNamed) {
  CommandPacket c;
  c.sequence = 3;
  c.motor_torque[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(DecodeCommandPacket(EncodeCommandPacket(c)).error,
            "command packet: motor_torque[4] is not finite (nan)");
  c.motor_torque[4] = 0;
  c.motor_torque[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(DecodeCommandPacket(EncodeCommandPacket(c)).error,
            "command packet: motor_torque[0] is not finite (inf)");

  c.motor_torque[0] = 0;
  std::vector<std::uint8_t> bytes = EncodeCommandPacket(c);
  // The mode and reserved words, with the CRC redone so only they are wrong.
  WriteU32(&bytes, 32, 7);
  WriteU32(&bytes, 12, Crc32(std::span(bytes).subspan(16)));
  EXPECT_EQ(DecodeCommandPacket(bytes).error,
            "command packet: mode is 7, expected 0 (run), 1 (damping) or 2 (estop)");
  bytes = EncodeCommandPacket(c);
  WriteU32(&bytes, 36, 1);
  WriteU32(&bytes, 12, Crc32(std::span(bytes).subspan(16)));
  EXPECT_EQ(DecodeCommandPacket(bytes).error, "command packet: reserved is 1, expected 0");
}

TEST(MarloPacketTest, CommandModeNames) {
  EXPECT_EQ(CommandModeName(CommandMode::kRun), "run");
  EXPECT_EQ(CommandModeName(CommandMode::kDamping), "damping");
  EXPECT_EQ(CommandModeName(CommandMode::kEstop), "estop");
}

}  // namespace
}  // namespace marlo::systems
