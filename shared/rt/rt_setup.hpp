// Real-time set-up (docs/design.md §6): memory locking for the process, then SCHED_FIFO, CPU affinity and a
// pre-faulted stack for the calling thread. Without the privileges it carries on with SCHED_OTHER and says so
// in the report (CI, a laptop): a refused SCHED_FIFO is not an error, the caller logs the report's text.
#pragma once

#include <cstddef>
#include <string>

namespace ildvs::rt {

struct ThreadSettings {
  int priority = 0;                      // SCHED_FIFO priority 1..99; 0: SCHED_OTHER on purpose
  int cpu = -1;                          // pin the thread to this CPU; -1: no pinning
  std::size_t prefault_stack_bytes = 0;  // stack touched at start so the loop never page-faults on it
};

struct Report {
  bool memory_locked = false;
  bool fifo = false;
  bool pinned = false;
  std::string text;  // what was got, "; "-separated, one line for the log
};

// Process-wide: mlockall(MCL_CURRENT | MCL_FUTURE) when `wanted`. Call before the threads start.
void lock_memory(bool wanted, Report& report);
// The calling thread: affinity, priority, stack pre-faulting. Threads it starts afterwards inherit the
// policy.
void configure_thread(const ThreadSettings& settings, Report& report);
// For a tool's main() before it starts threads: locked memory and SCHED_FIFO `priority` for the calling
// thread.
Report make_process_realtime(int priority);

}  // namespace ildvs::rt
