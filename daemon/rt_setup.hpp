// Real-time set-up of the control thread (docs/design.md §6): memory locking for the process, then
// SCHED_FIFO, CPU affinity and a pre-faulted stack for the calling thread. Without the privileges it carries
// on with SCHED_OTHER and says so once (CI, a laptop); the report goes to the log and to status.
#pragma once

#include <string>

#include "controld_config.hpp"

namespace ildvs::controld {

struct RtReport {
  bool memory_locked = false;
  bool fifo = false;
  bool pinned = false;
  std::string text;  // one line for the log
};

// Process-wide: mlockall(MCL_CURRENT | MCL_FUTURE). Call before the threads start.
void lock_memory(const RtConfig& config, RtReport& report);
// The calling thread: priority, affinity, stack pre-faulting.
void configure_rt_thread(const RtConfig& config, RtReport& report);

}  // namespace ildvs::controld
