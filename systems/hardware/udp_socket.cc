#include "systems/hardware/udp_socket.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace marlo::systems {
namespace {

// The socket address of `address`, and its length.
socklen_t ToSockaddr(const UdpAddress& address, sockaddr_storage* storage) {
  *storage = {};
  if (address.is_ipv6) {
    auto* sa = reinterpret_cast<sockaddr_in6*>(storage);
    sa->sin6_family = AF_INET6;
    sa->sin6_port = htons(address.port);
    std::memcpy(&sa->sin6_addr, address.ipv6.data(), 16);
    return sizeof(sockaddr_in6);
  }
  auto* sa = reinterpret_cast<sockaddr_in*>(storage);
  sa->sin_family = AF_INET;
  sa->sin_port = htons(address.port);
  sa->sin_addr.s_addr = htonl(address.ipv4);
  return sizeof(sockaddr_in);
}

UdpAddress FromSockaddr(const sockaddr_storage& storage) {
  UdpAddress address;
  if (storage.ss_family == AF_INET6) {
    const auto& sa = reinterpret_cast<const sockaddr_in6&>(storage);
    address.is_ipv6 = true;
    std::memcpy(address.ipv6.data(), &sa.sin6_addr, 16);
    address.port = ntohs(sa.sin6_port);
  } else {
    const auto& sa = reinterpret_cast<const sockaddr_in&>(storage);
    address.ipv4 = ntohl(sa.sin_addr.s_addr);
    address.port = ntohs(sa.sin_port);
  }
  return address;
}

[[noreturn]] void ThrowErrno(const std::string& what) {
  throw std::runtime_error("UdpSocket: " + what + " failed: " + std::strerror(errno));
}

// Datagrams of this protocol are a few hundred bytes; anything up to the
// UDP maximum is read whole so an oversized one is reported by its size.
constexpr std::size_t kMaxDatagram = 65536;

}  // namespace

UdpAddress UdpAddress::Parse(const std::string& host_port, const std::string& what) {
  const auto colon = host_port.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == host_port.size()) {
    throw std::invalid_argument(what + ": expected HOST:PORT, found '" + host_port + "'");
  }
  std::string host = host_port.substr(0, colon);
  const bool bracketed = host.size() >= 2 && host.front() == '[' && host.back() == ']';
  if (bracketed) host = host.substr(1, host.size() - 2);
  const std::string port_text = host_port.substr(colon + 1);
  std::size_t used = 0;
  long port = -1;
  try {
    port = std::stol(port_text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != port_text.size() || port < 0 || port > 65535) {
    throw std::invalid_argument(what + ": port '" + port_text + "' in '" + host_port +
                                "' is not a number in 0-65535");
  }
  addrinfo hints{};
  hints.ai_family = bracketed ? AF_INET6 : AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr) {
    throw std::invalid_argument(what + ": cannot resolve host '" + host + "' in '" + host_port +
                                "': " + gai_strerror(rc));
  }
  sockaddr_storage storage{};
  std::memcpy(&storage, found->ai_addr, found->ai_addrlen);
  UdpAddress address = FromSockaddr(storage);
  freeaddrinfo(found);
  address.port = static_cast<std::uint16_t>(port);
  return address;
}

std::string UdpAddress::ToString() const {
  if (is_ipv6) {
    char text[INET6_ADDRSTRLEN] = {};
    inet_ntop(AF_INET6, ipv6.data(), text, sizeof(text));
    return "[" + std::string(text) + "]:" + std::to_string(port);
  }
  return std::to_string((ipv4 >> 24) & 0xFF) + "." + std::to_string((ipv4 >> 16) & 0xFF) + "." +
         std::to_string((ipv4 >> 8) & 0xFF) + "." + std::to_string(ipv4 & 0xFF) + ":" +
         std::to_string(port);
}

UdpSocket::UdpSocket(const UdpAddress& local) : buffer_(kMaxDatagram) {
  fd_ = ::socket(local.is_ipv6 ? AF_INET6 : AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) ThrowErrno("socket() for " + local.ToString());
  sockaddr_storage sa{};
  const socklen_t length = ToSockaddr(local, &sa);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&sa), length) != 0) {
    const int saved = errno;
    ::close(fd_);
    errno = saved;
    ThrowErrno("bind to " + local.ToString());
  }
  sockaddr_storage bound{};
  socklen_t size = sizeof(bound);
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &size);
  local_ = FromSockaddr(bound);
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

UdpSocket::UdpSocket(UdpSocket&& other) noexcept
    : fd_(other.fd_), local_(other.local_), buffer_(std::move(other.buffer_)) {
  other.fd_ = -1;
}

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    local_ = other.local_;
    buffer_ = std::move(other.buffer_);
    other.fd_ = -1;
  }
  return *this;
}

void UdpSocket::SendTo(std::span<const std::uint8_t> bytes, const UdpAddress& to) {
  if (to.is_ipv6 != local_.is_ipv6) {
    throw std::runtime_error("UdpSocket: cannot send from " + local_.ToString() + " to " +
                             to.ToString() + ": one is IPv4, the other IPv6");
  }
  sockaddr_storage sa{};
  const socklen_t length = ToSockaddr(to, &sa);
  const ssize_t sent =
      ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&sa), length);
  if (sent < 0) ThrowErrno("send from " + local_.ToString() + " to " + to.ToString());
  if (static_cast<std::size_t>(sent) != bytes.size()) {
    throw std::runtime_error("UdpSocket: send from " + local_.ToString() + " to " + to.ToString() +
                             " wrote " + std::to_string(sent) + " of " +
                             std::to_string(bytes.size()) + " bytes");
  }
}

std::optional<Datagram> UdpSocket::Receive(std::chrono::microseconds timeout) {
  pollfd p{fd_, POLLIN, 0};
  // poll() takes milliseconds; round up so a short wait still waits.
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(timeout).count();
  for (;;) {
    const int ready = ::poll(&p, 1, static_cast<int>(ms));
    if (ready < 0 && errno == EINTR) return std::nullopt;  // a signal: let the caller look
    if (ready < 0) ThrowErrno("poll on " + local_.ToString());
    if (ready == 0) return std::nullopt;
    sockaddr_storage from{};
    socklen_t size = sizeof(from);
    const ssize_t got = ::recvfrom(fd_, buffer_.data(), buffer_.size(), 0,
                                   reinterpret_cast<sockaddr*>(&from), &size);
    if (got < 0) {
      // A previous send to a closed port reports ECONNREFUSED here on Linux.
      if (errno == ECONNREFUSED || errno == EAGAIN) continue;
      ThrowErrno("receive on " + local_.ToString());
    }
    Datagram d;
    d.bytes.assign(buffer_.begin(), buffer_.begin() + got);
    d.from = FromSockaddr(from);
    return d;
  }
}

}  // namespace marlo::systems
