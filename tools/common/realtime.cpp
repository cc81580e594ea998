#include "common/realtime.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace ildvs::tools {

std::string try_realtime(int priority) {
  if (priority <= 0) return "";
  sched_param p{};
  p.sched_priority = priority;
  std::string line;
  if (sched_setscheduler(0, SCHED_FIFO, &p) == 0) {
    line = "SCHED_FIFO priority " + std::to_string(priority);
  } else {
    line = std::string("SCHED_OTHER (SCHED_FIFO refused: ") + std::strerror(errno) + ")";
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    line += ", memory locked";
  } else {
    line += std::string(", memory not locked (") + std::strerror(errno) + ")";
  }
  return line;
}

}  // namespace ildvs::tools
