// FrameTransport over UDP on loopback, for machines with no CAN at all (a laptop demo): the same frames, one
// per datagram, between two ports on 127.0.0.1. Receive filters are applied here in user space, as the kernel
// does for SocketCAN. Only datagrams from the peer's port on 127.0.0.1 are frames; anything else (a stray
// packet from a process that had the port before, a second sender) is counted and dropped, never decoded.
// Datagram layout (little endian): u32 id (bit 31: extended id, bit 30: error frame), u8
// length, u8 flags (bit 0: FD, bit 1: bit-rate switch), u16 reserved (0), then `length` payload bytes.
#pragma once

#include <cstdint>
#include <vector>

#include "bus/bus_settings.hpp"
#include "bus/socket_transport.hpp"

namespace ildvs::bus {

inline constexpr std::size_t kUdpHeaderBytes = 8;

// The datagram codec (pure; tests and the transport use it). encode returns the datagram size.
std::size_t encode_datagram(const CanFrame& frame, std::uint8_t* out, std::size_t capacity);
bool decode_datagram(const std::uint8_t* in, std::size_t size, CanFrame& out);

struct UdpOptions {
  std::uint16_t local_port = 0;  // both set by the caller (make_robot_bus: from BusSettings, its defaults)
  std::uint16_t peer_port = 0;
  std::vector<IdFilter> filters;  // empty: every frame
  bool receive_errors = true;     // error frames (sent by fault injection) pass the filters
  int receive_buffer_bytes = 1 << 20;
};

class UdpTransport final : public SocketTransport {
 public:
  // Throws std::runtime_error naming the port and the system error (e.g. the port is in use).
  explicit UdpTransport(const UdpOptions& options);

  TxResult send(const CanFrame& frame) noexcept override;
  RxResult receive(CanFrame& out) noexcept override;
  std::uint64_t foreign_dropped() const noexcept override { return foreign_; }
  bool fd_capable() const noexcept override { return true; }

 private:
  UdpOptions options_;
  std::uint64_t foreign_ = 0;
};

}  // namespace ildvs::bus
