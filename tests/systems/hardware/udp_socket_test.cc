#include "systems/hardware/udp_socket.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace marlo::systems {
namespace {

using ::testing::HasSubstr;

TEST(UdpAddressTest, ParsesHostAndPort) {
  const UdpAddress a = UdpAddress::Parse("127.0.0.1:7700");
  EXPECT_EQ(a.ipv4, 0x7F000001u);
  EXPECT_EQ(a.port, 7700);
  EXPECT_EQ(a.ToString(), "127.0.0.1:7700");
  EXPECT_EQ(UdpAddress::Parse("localhost:0").ToString(), "127.0.0.1:0");
  EXPECT_EQ(UdpAddress::Parse("0.0.0.0:65535").ToString(), "0.0.0.0:65535");
}

TEST(UdpAddressTest, BadTextNamesWhatAndTheText) {
  auto error = [](const std::string& text) {
    try {
      UdpAddress::Parse(text, "robot");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("127.0.0.1"), "robot: expected HOST:PORT, found '127.0.0.1'");
  EXPECT_EQ(error(":7700"), "robot: expected HOST:PORT, found ':7700'");
  EXPECT_EQ(error("127.0.0.1:"), "robot: expected HOST:PORT, found '127.0.0.1:'");
  EXPECT_EQ(error("127.0.0.1:70000"),
            "robot: port '70000' in '127.0.0.1:70000' is not a number in 0-65535");
  EXPECT_EQ(error("127.0.0.1:77x"),
            "robot: port '77x' in '127.0.0.1:77x' is not a number in 0-65535");
}

TEST(UdpAddressTest, ParsesIpv6InBrackets) {
  const UdpAddress a = UdpAddress::Parse("[::1]:7700");
  EXPECT_TRUE(a.is_ipv6);
  EXPECT_EQ(a.port, 7700);
  EXPECT_EQ(a.ipv6[15], 1);
  EXPECT_EQ(a.ToString(), "[::1]:7700");
  EXPECT_NE(a, UdpAddress::Parse("127.0.0.1:7700"));
}

TEST(UdpSocketTest, SendsAndReceivesOverIpv6Loopback) {
  UdpSocket a(UdpAddress::Parse("[::1]:0"));
  UdpSocket b(UdpAddress::Parse("[::1]:0"));
  const std::vector<std::uint8_t> hello = {1, 2, 3};
  a.SendTo(hello, b.local_address());
  auto got = b.Receive(std::chrono::seconds(10));
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->bytes, hello);
  EXPECT_EQ(got->from, a.local_address());
  EXPECT_EQ(got->from.ToString().rfind("[::1]:", 0), 0u);
  // A family mismatch is an error naming both addresses, not a silent drop.
  UdpSocket v4(UdpAddress::Parse("127.0.0.1:0"));
  EXPECT_THAT([&] { v4.SendTo(hello, b.local_address()); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  ::testing::HasSubstr("one is IPv4, the other IPv6")));
}

TEST(UdpSocketTest, SendsAndReceivesOverLoopback) {
  UdpSocket a(UdpAddress::Parse("127.0.0.1:0"));
  UdpSocket b(UdpAddress::Parse("127.0.0.1:0"));
  EXPECT_NE(a.local_address().port, 0);
  const std::vector<std::uint8_t> hello = {1, 2, 3, 250};
  a.SendTo(hello, b.local_address());
  const auto got = b.Receive(std::chrono::seconds(5));
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->bytes, hello);
  EXPECT_EQ(got->from, a.local_address());
  // Nothing else has arrived: a zero timeout returns at once.
  EXPECT_FALSE(b.Receive(std::chrono::microseconds(0)).has_value());
  EXPECT_FALSE(b.Receive(std::chrono::milliseconds(1)).has_value());
}

TEST(UdpSocketTest, MovedSocketKeepsItsPort) {
  UdpSocket a(UdpAddress::Parse("127.0.0.1:0"));
  const UdpAddress where = a.local_address();
  UdpSocket moved(std::move(a));
  EXPECT_EQ(moved.local_address(), where);
  UdpSocket sender(UdpAddress::Parse("127.0.0.1:0"));
  sender.SendTo(std::vector<std::uint8_t>{9}, where);
  ASSERT_TRUE(moved.Receive(std::chrono::seconds(5)).has_value());
}

TEST(UdpSocketTest, BindErrorNamesTheAddressAndErrno) {
  UdpSocket a(UdpAddress::Parse("127.0.0.1:0"));
  const UdpAddress taken = a.local_address();
  try {
    UdpSocket b(taken);
    FAIL() << "bound a port that is in use";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "UdpSocket: bind to " + taken.ToString() + " failed: Address already in use");
  }
  // 192.0.2.1 (TEST-NET-1) is no address of this machine.
  EXPECT_THAT([] { UdpSocket c(UdpAddress::Parse("192.0.2.1:0")); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr(
                  "UdpSocket: bind to 192.0.2.1:0 failed: Cannot assign requested address")));
}

}  // namespace
}  // namespace marlo::systems
