// The small interface between the protocol engines (pose mode, CiA 402 joint mode) and the wire, so both
// protocols run on both transports: SocketCAN (CAN_RAW) and the user-space UDP transport. send and receive
// never block.
#pragma once

#include <cstdint>

#include "bus/can_frame.hpp"

namespace ildvs::bus {

enum class TxResult : std::uint8_t {
  sent,
  queue_full,  // ENOBUFS / EAGAIN: the transmit queue is full (the bus is saturated or down)
  error,       // any other failure (interface gone, bad frame)
};

enum class RxResult : std::uint8_t { frame, empty, error };

class FrameTransport {
 public:
  virtual ~FrameTransport() = default;
  virtual TxResult send(const CanFrame& frame) noexcept = 0;
  // One pending frame, or empty. Error frames arrive as frames with `error` set.
  virtual RxResult receive(CanFrame& out) noexcept = 0;
  // Blocks up to timeout_ms for a frame to become readable. For simulators and tools, never the RT thread.
  virtual bool wait_readable(int timeout_ms) noexcept = 0;
  // Frames the OS dropped because the receive queue was full (SocketCAN's SO_RXQ_OVFL), since construction.
  virtual std::uint64_t receive_drops() const noexcept { return 0; }
  // Datagrams from anyone but the configured peer, dropped unread (UDP only: a CAN bus has no sender
  // address).
  virtual std::uint64_t foreign_dropped() const noexcept { return 0; }
  virtual bool fd_capable() const noexcept = 0;
};

}  // namespace ildvs::bus
