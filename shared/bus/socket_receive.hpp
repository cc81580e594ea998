// recvmsg with the kernel's reception timestamp (SO_TIMESTAMPNS, CLOCK_REALTIME, converted to
// CLOCK_MONOTONIC) and its drop counter (SO_RXQ_OVFL): the one receive path of both socket transports. No
// allocation.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <cstdint>

namespace ildvs::bus::detail {

// Enables SO_TIMESTAMPNS and SO_RXQ_OVFL on `fd`; false with errno set when the kernel refuses.
bool enable_receive_metadata(int fd);

struct Received {
  ssize_t bytes = -1;         // recvmsg's result (-1 with errno)
  std::int64_t stamp_ns = 0;  // CLOCK_MONOTONIC; the time of the call when the kernel gave no timestamp
  std::uint32_t drops = 0;    // the socket's cumulative drop count, when reported
  bool has_drops = false;
};

// Maps kernel reception stamps (CLOCK_REALTIME) to CLOCK_MONOTONIC. The offset between the clocks is measured
// by bracketing a realtime read between two monotonic reads (tightest of three) and re-measured when the
// stamps have moved on by 100 ms or jumped backwards (a clock step), so most frames cost no clock read at
// all.
class StampMapper {
 public:
  std::int64_t to_monotonic(std::int64_t realtime_ns) noexcept;

 private:
  void measure(std::int64_t realtime_ns) noexcept;
  std::int64_t offset_ns_ = 0;    // realtime − monotonic
  std::int64_t measured_at_ = 0;  // the realtime stamp at the last measurement
  bool valid_ = false;
};

// `source` (optional, e.g. a sockaddr_in) receives the sender's address; `source_size` is its capacity.
Received receive_with_metadata(int fd, void* buffer, std::size_t size, StampMapper& stamps,
                               void* source = nullptr, std::size_t source_size = 0);

// poll() for readability, for non-RT callers.
bool wait_readable(int fd, int timeout_ms);

}  // namespace ildvs::bus::detail
