#include "bus/socket_receive.hpp"

#include <poll.h>
#include <sys/socket.h>

#include <cstring>
#include <ctime>

#include "bus/clock.hpp"

namespace ildvs::bus::detail {

bool enable_receive_metadata(int fd) {
  const int on = 1;
  return setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) == 0 &&
         setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on) == 0;
}

Received receive_with_metadata(int fd, void* buffer, std::size_t size) {
  iovec iov{buffer, size};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  Received r;
  r.bytes = recvmsg(fd, &msg, MSG_DONTWAIT);
  if (r.bytes < 0) return r;
  const std::int64_t mono = monotonic_now_ns();
  r.stamp_ns = mono;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SO_TIMESTAMPNS) {
      timespec kernel{};
      std::memcpy(&kernel, CMSG_DATA(c), sizeof kernel);
      timespec real{};
      clock_gettime(CLOCK_REALTIME, &real);
      // How long ago the kernel stamped the frame, on the realtime clock, applied to the monotonic clock.
      const std::int64_t age = (static_cast<std::int64_t>(real.tv_sec) - kernel.tv_sec) * 1'000'000'000 +
                               (real.tv_nsec - kernel.tv_nsec);
      if (age >= 0 && age < 10'000'000'000) r.stamp_ns = mono - age;
    } else if (c->cmsg_type == SO_RXQ_OVFL) {
      std::memcpy(&r.drops, CMSG_DATA(c), sizeof r.drops);
      r.has_drops = true;
    }
  }
  return r;
}

bool wait_readable(int fd, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  return poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN);
}

}  // namespace ildvs::bus::detail
