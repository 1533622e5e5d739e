#include "systems/hardware/marlo_packet.h"

#include <bit>
#include <cmath>
#include <cstdio>

namespace marlo::systems {
namespace {

constexpr std::array<std::uint32_t, 256> MakeCrcTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}
constexpr std::array<std::uint32_t, 256> kCrcTable = MakeCrcTable();

std::string Hex(std::uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof(text), "0x%08X", value);
  return text;
}

// Appends fields little-endian, whatever the host's byte order.
class Writer {
 public:
  explicit Writer(std::size_t capacity) { bytes_.reserve(capacity); }
  void U16(std::uint16_t v) { Unsigned(v, 2); }
  void U32(std::uint32_t v) { Unsigned(v, 4); }
  void U64(std::uint64_t v) { Unsigned(v, 8); }
  void F64(double v) { U64(std::bit_cast<std::uint64_t>(v)); }
  template <std::size_t N>
  void F64s(const std::array<double, N>& values) {
    for (double v : values) F64(v);
  }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  void Unsigned(std::uint64_t v, int size) {
    for (int i = 0; i < size; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t> bytes_;
};

// Reads fields little-endian; the first non-finite double is remembered with
// its field name, so the caller reports the field and not just "bad data".
class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  std::uint16_t U16() { return static_cast<std::uint16_t>(Unsigned(2)); }
  std::uint32_t U32() { return static_cast<std::uint32_t>(Unsigned(4)); }
  std::uint64_t U64() { return Unsigned(8); }
  double F64(std::string_view field) {
    const double v = std::bit_cast<double>(U64());
    if (!std::isfinite(v) && bad_field_.empty()) {
      bad_field_ = std::string(field) + " is not finite (" + (std::isnan(v) ? "nan" : "inf") + ")";
    }
    return v;
  }
  template <std::size_t N>
  void F64s(std::string_view field, std::array<double, N>* values) {
    for (std::size_t i = 0; i < N; ++i) {
      (*values)[i] = F64(std::string(field) + "[" + std::to_string(i) + "]");
    }
  }
  const std::string& bad_field() const { return bad_field_; }

 private:
  std::uint64_t Unsigned(int size) {
    std::uint64_t v = 0;
    for (int i = 0; i < size; ++i) v |= static_cast<std::uint64_t>(bytes_[offset_ + i]) << (8 * i);
    offset_ += static_cast<std::size_t>(size);
    return v;
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t offset_ = 0;
  std::string bad_field_;
};

std::vector<std::uint8_t> Frame(PacketType type, std::vector<std::uint8_t> payload) {
  Writer header(kPacketHeaderSize + payload.size());
  header.U32(kPacketMagic);
  header.U16(kProtocolVersion);
  header.U16(static_cast<std::uint16_t>(type));
  header.U32(static_cast<std::uint32_t>(payload.size()));
  header.U32(Crc32(payload));
  std::vector<std::uint8_t>& bytes = header.bytes();
  bytes.insert(bytes.end(), payload.begin(), payload.end());
  return std::move(bytes);
}

std::string_view TypeName(std::uint16_t type) {
  if (type == static_cast<std::uint16_t>(PacketType::kSensor)) return "sensor";
  if (type == static_cast<std::uint16_t>(PacketType::kCommand)) return "command";
  return "unknown";
}

// Checks the header of a packet of `type`; returns the error or "".
std::string CheckFrame(std::span<const std::uint8_t> bytes, PacketType type,
                       std::size_t payload_size) {
  const std::string what = std::string(TypeName(static_cast<std::uint16_t>(type))) + " packet: ";
  if (bytes.size() < kPacketHeaderSize) {
    return what + std::to_string(bytes.size()) + " bytes, shorter than the " +
           std::to_string(kPacketHeaderSize) + "-byte header";
  }
  Reader header(bytes);
  const std::uint32_t magic = header.U32();
  const std::uint16_t version = header.U16();
  const std::uint16_t got_type = header.U16();
  const std::uint32_t length = header.U32();
  const std::uint32_t crc = header.U32();
  if (magic != kPacketMagic) {
    return what + "magic is " + Hex(magic) + ", expected " + Hex(kPacketMagic) + " (\"MRLO\")";
  }
  if (version != kProtocolVersion) {
    return what + "version is " + std::to_string(version) + ", this build speaks version " +
           std::to_string(kProtocolVersion);
  }
  if (got_type != static_cast<std::uint16_t>(type)) {
    return what + "type is " + std::to_string(got_type) + " (" + std::string(TypeName(got_type)) +
           "), expected " + std::to_string(static_cast<std::uint16_t>(type));
  }
  if (length != payload_size) {
    return what + "payload_length is " + std::to_string(length) + ", expected " +
           std::to_string(payload_size);
  }
  if (bytes.size() != kPacketHeaderSize + payload_size) {
    return what + "datagram is " + std::to_string(bytes.size()) +
           " bytes, header and payload_length say " +
           std::to_string(kPacketHeaderSize + payload_size);
  }
  const std::uint32_t actual = Crc32(bytes.subspan(kPacketHeaderSize));
  if (actual != crc) {
    return what + "payload_crc32 is " + Hex(crc) + " but the payload's CRC-32 is " + Hex(actual);
  }
  return "";
}

}  // namespace

std::string_view CommandModeName(CommandMode mode) {
  switch (mode) {
    case CommandMode::kRun:
      return "run";
    case CommandMode::kDamping:
      return "damping";
    case CommandMode::kEstop:
      return "estop";
  }
  return "unknown";
}

std::uint32_t Crc32(std::span<const std::uint8_t> bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::uint8_t b : bytes) c = kCrcTable[(c ^ b) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::vector<std::uint8_t> EncodeSensorPacket(const SensorPacket& packet) {
  const MarloSensorMessage& m = packet.message;
  Writer w(kSensorPayloadSize);
  w.U64(m.sequence);
  w.U64(packet.command_sequence);
  w.F64(m.time);
  w.F64s(m.motor_position);
  w.F64s(m.motor_velocity);
  w.F64s(m.imu_orientation);
  w.F64s(m.imu_angular_velocity);
  w.F64s(m.imu_linear_acceleration);
  w.F64s(m.leg_force);
  return Frame(PacketType::kSensor, std::move(w.bytes()));
}

std::vector<std::uint8_t> EncodeCommandPacket(const CommandPacket& packet) {
  Writer w(kCommandPayloadSize);
  w.U64(packet.sequence);
  w.U64(packet.sensor_sequence);
  w.U32(static_cast<std::uint32_t>(packet.mode));
  w.U32(0);
  w.F64s(packet.motor_torque);
  return Frame(PacketType::kCommand, std::move(w.bytes()));
}

Decoded<SensorPacket> DecodeSensorPacket(std::span<const std::uint8_t> bytes) {
  Decoded<SensorPacket> out;
  out.error = CheckFrame(bytes, PacketType::kSensor, kSensorPayloadSize);
  if (!out.ok()) return out;
  Reader r(bytes.subspan(kPacketHeaderSize));
  MarloSensorMessage& m = out.packet.message;
  m.sequence = r.U64();
  out.packet.command_sequence = r.U64();
  m.time = r.F64("time");
  r.F64s("motor_position", &m.motor_position);
  r.F64s("motor_velocity", &m.motor_velocity);
  r.F64s("imu_orientation", &m.imu_orientation);
  r.F64s("imu_angular_velocity", &m.imu_angular_velocity);
  r.F64s("imu_linear_acceleration", &m.imu_linear_acceleration);
  r.F64s("leg_force", &m.leg_force);
  if (!r.bad_field().empty()) out.error = "sensor packet: " + r.bad_field();
  return out;
}

Decoded<CommandPacket> DecodeCommandPacket(std::span<const std::uint8_t> bytes) {
  Decoded<CommandPacket> out;
  out.error = CheckFrame(bytes, PacketType::kCommand, kCommandPayloadSize);
  if (!out.ok()) return out;
  Reader r(bytes.subspan(kPacketHeaderSize));
  CommandPacket& c = out.packet;
  c.sequence = r.U64();
  c.sensor_sequence = r.U64();
  const std::uint32_t mode = r.U32();
  const std::uint32_t reserved = r.U32();
  r.F64s("motor_torque", &c.motor_torque);
  if (mode > static_cast<std::uint32_t>(CommandMode::kEstop)) {
    out.error = "command packet: mode is " + std::to_string(mode) +
                ", expected 0 (run), 1 (damping) or 2 (estop)";
  } else if (reserved != 0) {
    out.error = "command packet: reserved is " + std::to_string(reserved) + ", expected 0";
  } else if (!r.bad_field().empty()) {
    out.error = "command packet: " + r.bad_field();
  }
  c.mode = static_cast<CommandMode>(mode);
  return out;
}

}  // namespace marlo::systems
