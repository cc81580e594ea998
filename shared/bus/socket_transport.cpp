#include "bus/socket_transport.hpp"

#include <sys/socket.h>
#include <unistd.h>

namespace ildvs::bus {

SocketTransport::~SocketTransport() {
  if (socket_ >= 0) close(socket_);
}

bool SocketTransport::wait_readable(int timeout_ms) noexcept {
  return detail::wait_readable(socket_, timeout_ms);
}

void SocketTransport::set_receive_buffer(int bytes) noexcept {
  if (setsockopt(socket_, SOL_SOCKET, SO_RCVBUFFORCE, &bytes, sizeof bytes) < 0) {
    setsockopt(socket_, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes);
  }
}

}  // namespace ildvs::bus
