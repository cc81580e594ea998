#include "bus/socket_receive.hpp"

#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cstring>
#include <ctime>

#include "bus/clock.hpp"

namespace ildvs::bus::detail {

bool enable_receive_metadata(int fd) {
  const int on = 1;
  return setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) == 0 &&
         setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on) == 0;
}

namespace {
std::int64_t read_ns(clockid_t id) noexcept {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
}  // namespace

void StampMapper::measure(std::int64_t realtime_ns) noexcept {
  std::int64_t best_width = -1;
  for (int i = 0; i < 3; ++i) {
    const std::int64_t m0 = read_ns(CLOCK_MONOTONIC);
    const std::int64_t r = read_ns(CLOCK_REALTIME);
    const std::int64_t m1 = read_ns(CLOCK_MONOTONIC);
    if (best_width < 0 || m1 - m0 < best_width) {
      best_width = m1 - m0;
      offset_ns_ = r - (m0 + (m1 - m0) / 2);
    }
  }
  measured_at_ = realtime_ns;
  valid_ = true;
}

std::int64_t StampMapper::to_monotonic(std::int64_t realtime_ns) noexcept {
  if (!valid_ || realtime_ns - measured_at_ > 100'000'000 || realtime_ns < measured_at_) measure(realtime_ns);
  return realtime_ns - offset_ns_;
}

Received receive_with_metadata(int fd, void* buffer, std::size_t size, StampMapper& stamps, void* source,
                               std::size_t source_size) {
  iovec iov{buffer, size};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  msg.msg_name = source;
  msg.msg_namelen = static_cast<socklen_t>(source_size);
  Received r;
  r.bytes = recvmsg(fd, &msg, MSG_DONTWAIT);
  if (r.bytes < 0) return r;
  bool stamped = false;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SO_TIMESTAMPNS) {
      timespec kernel{};
      std::memcpy(&kernel, CMSG_DATA(c), sizeof kernel);
      // A frame cannot have been received after it is read: a CLOCK_REALTIME step between two of the
      // mapper's offset measurements (NTP on a robot PC; the guest's clocks in user-mode Linux, seen 53 to
      // 75 ms ahead) would otherwise stamp it in the future, where the controller's watchdog cannot judge
      // its age.
      r.stamp_ns = std::min(
          stamps.to_monotonic(static_cast<std::int64_t>(kernel.tv_sec) * 1'000'000'000 + kernel.tv_nsec),
          clock::monotonic_ns());
      stamped = true;
    } else if (c->cmsg_type == SO_RXQ_OVFL) {
      std::memcpy(&r.drops, CMSG_DATA(c), sizeof r.drops);
      r.has_drops = true;
    }
  }
  if (!stamped) r.stamp_ns = clock::monotonic_ns();
  return r;
}

bool wait_readable(int fd, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  return poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN);
}

}  // namespace ildvs::bus::detail
