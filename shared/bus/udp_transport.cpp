#include "bus/udp_transport.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "bus/socket_receive.hpp"

namespace ildvs::bus {
namespace {

constexpr std::uint32_t kExtendedBit = 1u << 31;
constexpr std::uint32_t kErrorBit = 1u << 30;

sockaddr_in loopback(std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

}  // namespace

std::size_t encode_datagram(const CanFrame& f, std::uint8_t* out, std::size_t capacity) {
  if (capacity < kUdpHeaderBytes + f.len || f.len > kFdMaxLen) return 0;
  const std::uint32_t id = f.id | (f.extended ? kExtendedBit : 0u) | (f.error ? kErrorBit : 0u);
  for (int i = 0; i < 4; ++i)
    out[i] = static_cast<std::uint8_t>(id >> (8 * i));
  out[4] = f.len;
  out[5] = static_cast<std::uint8_t>((f.fd ? 1u : 0u) | (f.brs ? 2u : 0u));
  out[6] = out[7] = 0;
  std::memcpy(out + kUdpHeaderBytes, f.data.data(), f.len);
  return kUdpHeaderBytes + f.len;
}

bool decode_datagram(const std::uint8_t* in, std::size_t size, CanFrame& out) {
  if (size < kUdpHeaderBytes) return false;
  std::uint32_t id = 0;
  for (int i = 0; i < 4; ++i)
    id |= static_cast<std::uint32_t>(in[i]) << (8 * i);
  const std::uint8_t len = in[4];
  const bool fd = in[5] & 1u;
  if ((in[5] & ~3u) != 0 || in[6] != 0 || in[7] != 0) return false;
  if (size != kUdpHeaderBytes + len || (fd ? !valid_fd_length(len) : len > kClassicMaxLen)) return false;
  out = CanFrame{};
  out.extended = id & kExtendedBit;
  out.error = id & kErrorBit;
  out.id = id & ~(kExtendedBit | kErrorBit);
  if (!out.extended && !out.error && out.id > 0x7FF) return false;
  out.len = len;
  out.fd = fd;
  out.brs = fd && (in[5] & 2u);
  std::memcpy(out.data.data(), in + kUdpHeaderBytes, len);
  return true;
}

UdpTransport::UdpTransport(const UdpOptions& o) : options_(o) {
  const std::string where = "udp 127.0.0.1:" + std::to_string(o.local_port);
  socket_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (socket_ < 0) throw std::runtime_error(where + ": cannot open a socket: " + std::strerror(errno));
  const sockaddr_in local = loopback(o.local_port);
  set_receive_buffer(o.receive_buffer_bytes);
  if (!detail::enable_receive_metadata(socket_) ||
      bind(socket_, reinterpret_cast<const sockaddr*>(&local), sizeof local) < 0) {
    throw std::runtime_error(where + ": cannot bind: " + std::strerror(errno));  // ~SocketTransport closes
  }
}

TxResult UdpTransport::send(const CanFrame& f) noexcept {
  std::uint8_t buf[kUdpHeaderBytes + kFdMaxLen];
  const std::size_t n = encode_datagram(f, buf, sizeof buf);
  if (n == 0) return TxResult::error;
  const sockaddr_in peer = loopback(options_.peer_port);
  // Unconnected sendto: nobody listening yet is a frame nobody received, as on a bus, not an error.
  const ssize_t r =
      sendto(socket_, buf, n, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&peer), sizeof peer);
  if (r == static_cast<ssize_t>(n)) return TxResult::sent;
  if (r < 0 && (errno == ENOBUFS || errno == EAGAIN)) return TxResult::queue_full;
  if (r < 0 && errno == ECONNREFUSED) return TxResult::sent;
  return TxResult::error;
}

RxResult UdpTransport::receive(CanFrame& out) noexcept {
  std::uint8_t buf[kUdpHeaderBytes + kFdMaxLen + 1];
  // Skips frames the filters reject; bounded so a flood cannot keep the caller here.
  for (int i = 0; i < 1024; ++i) {
    sockaddr_in source{};
    const detail::Received r =
        detail::receive_with_metadata(socket_, buf, sizeof buf, stamps_, &source, sizeof source);
    if (r.bytes < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return RxResult::empty;
      if (errno == ECONNREFUSED) continue;
      return RxResult::error;
    }
    if (source.sin_family != AF_INET || source.sin_port != htons(options_.peer_port) ||
        source.sin_addr.s_addr != htonl(INADDR_LOOPBACK)) {
      ++foreign_;
      continue;
    }
    if (r.has_drops) drops_ = r.drops;
    if (!decode_datagram(buf, static_cast<std::size_t>(r.bytes), out)) return RxResult::error;
    out.stamp_ns = r.stamp_ns;
    if (out.error ? options_.receive_errors
                  : (options_.filters.empty() || (!out.extended && accepted(options_.filters, out.id)))) {
      return RxResult::frame;
    }
  }
  return RxResult::empty;
}

}  // namespace ildvs::bus
