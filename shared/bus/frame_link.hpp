// What both protocol engines do with their transport: send a frame and account for the result, read frames
// and turn error frames into fault bits, and keep the BusHealth counters. RT-safe: no allocation, no
// blocking.
#pragma once

#include "bus/frame_transport.hpp"
#include "bus/robot_bus.hpp"

namespace ildvs::bus {

class FrameLink {
 public:
  explicit FrameLink(FrameTransport& transport) : transport_(transport) {}

  // false when the frame was not queued (tx_overflow or io_error raised).
  bool send(const CanFrame& frame) noexcept;
  // The next data frame (error frames are consumed here and raise their faults). false when nothing is
  // pending or the read failed (io_error raised).
  bool receive(CanFrame& out) noexcept;

  void raise(std::uint32_t faults) noexcept { health_.faults |= faults; }
  void count_error() noexcept { ++health_.errors; }
  void set_emergency(std::uint8_t node, std::uint16_t code) noexcept {
    health_.emergency_node = node;
    health_.emergency_code = code;
  }
  BusHealth health() const noexcept;
  void clear_faults() noexcept;

 private:
  // A failed send or read: raises `fault`, counts one error; false, for the caller to return.
  bool failed(std::uint32_t fault) noexcept {
    raise(fault);
    count_error();
    return false;
  }

  FrameTransport& transport_;
  BusHealth health_;
  std::uint64_t drops_at_reset_ = 0;
};

}  // namespace ildvs::bus
