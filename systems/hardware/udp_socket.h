#pragma once
// A small UDP socket (IPv4 or IPv6): bind, send a datagram, receive one with
// a timeout.
// Errors are std::runtime_error naming the address and the errno text, e.g.
//   "UdpSocket: bind to 127.0.0.1:7700 failed: Address already in use".

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace marlo::systems {

// An IPv4 or IPv6 address and port, resolved once (sending must not
// resolve names).
struct UdpAddress {
  std::uint32_t ipv4 = 0;  // host byte order
  std::uint16_t port = 0;
  bool is_ipv6 = false;
  std::array<std::uint8_t, 16> ipv6{};  // network order, when is_ipv6

  // "HOST:PORT" (HOST a dotted quad or a name such as localhost) or
  // "[IPV6]:PORT" (e.g. [::1]:7700); PORT 0-65535. Throws
  // std::invalid_argument naming `what` and the text.
  static UdpAddress Parse(const std::string& host_port, const std::string& what = "address");
  std::string ToString() const;
  bool operator==(const UdpAddress&) const = default;
};

struct Datagram {
  std::vector<std::uint8_t> bytes;
  UdpAddress from;
};

class UdpSocket {
 public:
  // Binds to `local` (port 0: the system picks one; see local_address()).
  // An IPv4 socket sends to IPv4 addresses, an IPv6 one to IPv6 addresses.
  explicit UdpSocket(const UdpAddress& local);
  ~UdpSocket();
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // The bound address, with the port the system chose.
  const UdpAddress& local_address() const { return local_; }

  void SendTo(std::span<const std::uint8_t> bytes, const UdpAddress& to);
  // The next datagram, waiting at most `timeout` (zero: only what has
  // already arrived); nullopt when none came.
  std::optional<Datagram> Receive(std::chrono::microseconds timeout);

 private:
  int fd_ = -1;
  UdpAddress local_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace marlo::systems
