// The UDP transport on real loopback sockets (no processes): frames from the peer arrive; datagrams from any
// other sender, valid-looking or not, are counted and dropped, never a frame and never an I/O fault.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "bus/free_udp_ports.hpp"
#include "bus/udp_transport.hpp"

namespace ildvs::bus {
namespace {

CanFrame frame(std::uint32_t id, std::uint8_t first_byte) {
  CanFrame f;
  f.id = id;
  f.len = 2;
  f.data[0] = first_byte;
  f.data[1] = 0x5A;
  return f;
}

// Sends `bytes` to 127.0.0.1:`port` from a socket of its own (a port nobody configured).
void send_from_stranger(std::uint16_t port, const std::uint8_t* bytes, std::size_t size) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port);
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(::sendto(fd, bytes, size, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to),
            static_cast<ssize_t>(size));
  ::close(fd);
}

// Reads until a frame arrives or the socket stays empty for 1 s (loopback delivery is immediate; the bound
// only keeps a broken transport from hanging the test).
RxResult receive_within_a_second(UdpTransport& t, CanFrame& out) {
  for (int i = 0; i < 100; ++i) {
    const RxResult r = t.receive(out);
    if (r != RxResult::empty) return r;
    t.wait_readable(10);
  }
  return RxResult::empty;
}

TEST(UdpTransport, DropsDatagramsFromAnyoneButThePeerAndCountsThem) {
  const auto [a_port, b_port] = free_loopback_udp_ports();
  ASSERT_NE(a_port, b_port);
  UdpTransport a(UdpOptions{a_port, b_port, {}, true, 1 << 16});
  UdpTransport b(UdpOptions{b_port, a_port, {}, true, 1 << 16});

  // A stranger's well-formed frame datagram, then one that is not a frame at all (an RTPS packet, say), then
  // the peer's frame: only the peer's is read.
  std::uint8_t forged[kUdpHeaderBytes + 2];
  ASSERT_EQ(encode_datagram(frame(0x123, 0xEE), forged, sizeof forged), sizeof forged);
  send_from_stranger(a_port, forged, sizeof forged);
  const std::uint8_t rtps[] = {'R', 'T', 'P', 'S', 2, 1, 1, 16, 0, 0, 0, 0};
  send_from_stranger(a_port, rtps, sizeof rtps);
  ASSERT_EQ(b.send(frame(0x321, 0x01)), TxResult::sent);

  CanFrame got;
  ASSERT_EQ(receive_within_a_second(a, got), RxResult::frame);
  EXPECT_EQ(got.id, 0x321u);
  EXPECT_EQ(got.data[0], 0x01);
  EXPECT_EQ(a.foreign_dropped(), 2u);
  EXPECT_EQ(a.receive(got), RxResult::empty);
  EXPECT_EQ(b.foreign_dropped(), 0u);
}

TEST(UdpTransport, FreePortsAreBindableAndDistinct) {
  const auto [first, second] = free_loopback_udp_ports();
  EXPECT_NE(first, second);
  EXPECT_GT(first, 0);
  EXPECT_GT(second, 0);
  UdpTransport bound(UdpOptions{first, second, {}, true, 1 << 16});
  // The port is now taken: a second transport on it fails naming the port.
  try {
    UdpTransport clash(UdpOptions{first, second, {}, true, 1 << 16});
    ADD_FAILURE() << "a second bind to port " << first << " succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(first)), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ildvs::bus
