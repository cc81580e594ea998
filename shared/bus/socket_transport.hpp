// What the SocketCAN and the UDP transports share: the non-blocking socket each owns (closed on destruction,
// also when a derived constructor throws), the kernel's drop count and reception-stamp mapping
// (socket_receive.hpp), the receive buffer's size and poll()-based waiting.
#pragma once

#include <cstdint>

#include "bus/frame_transport.hpp"
#include "bus/socket_receive.hpp"

namespace ildvs::bus {

class SocketTransport : public FrameTransport {
 public:
  ~SocketTransport() override;
  SocketTransport(const SocketTransport&) = delete;
  SocketTransport& operator=(const SocketTransport&) = delete;

  bool wait_readable(int timeout_ms) noexcept override;
  std::uint64_t receive_drops() const noexcept override { return drops_; }

 protected:
  SocketTransport() = default;
  // Room for frames that arrive while the process is not scheduled: SO_RCVBUFFORCE (root may exceed
  // rmem_max), else SO_RCVBUF.
  void set_receive_buffer(int bytes) noexcept;

  int socket_ = -1;  // set by the derived constructor
  std::uint64_t drops_ = 0;
  detail::StampMapper stamps_;
};

}  // namespace ildvs::bus
