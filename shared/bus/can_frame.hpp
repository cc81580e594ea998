// One CAN or CAN FD frame as the protocol code sees it, independent of the transport (SocketCAN or UDP). A
// plain value type: no allocation, trivially copyable, so frames can be kept in fixed arrays in the RT path.
#pragma once

#include <array>
#include <cstdint>
#include <span>

namespace ildvs::bus {

inline constexpr std::size_t kClassicMaxLen = 8;
inline constexpr std::size_t kFdMaxLen = 64;

struct CanFrame {
  std::uint32_t id = 0;   // 11-bit (or 29-bit when `extended`) identifier, without flag bits
  std::uint8_t len = 0;   // payload bytes: 0..8 classic, one of the FD lengths up to 64
  bool fd = false;        // a CAN FD frame (FDF)
  bool brs = false;       // FD bit-rate switch: the data phase runs at the data bitrate
  bool extended = false;  // 29-bit identifier
  bool error =
      false;  // an error frame from the controller (SocketCAN CAN_ERR_FLAG); `id` holds the class bits
  std::array<std::uint8_t, kFdMaxLen> data{};
  std::int64_t stamp_ns =
      0;  // reception time, CLOCK_MONOTONIC (kernel timestamp where the transport has one)

  std::span<const std::uint8_t> payload() const { return {data.data(), len}; }
};

// An empty frame of `len` payload bytes (zeros) to fill; an FD frame switches the bit rate for its data
// phase.
constexpr CanFrame blank_frame(std::uint32_t id, std::uint8_t len, bool fd = false) {
  CanFrame f;
  f.id = id;
  f.len = len;
  f.fd = fd;
  f.brs = fd;
  return f;
}

// The payload lengths a CAN FD frame can have (DLC 0..15).
constexpr bool valid_fd_length(std::size_t n) {
  return n <= 8 || n == 12 || n == 16 || n == 20 || n == 24 || n == 32 || n == 48 || n == 64;
}

// Same frame on the wire: identifier, kind and payload (timestamps ignored).
bool same_wire_frame(const CanFrame& a, const CanFrame& b);

}  // namespace ildvs::bus
