#include "rt/rt_setup.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace ildvs::rt {
namespace {

void note(Report& r, const std::string& s) {
  if (!r.text.empty()) r.text += "; ";
  r.text += s;
}

// Touches `bytes` of stack below the current frame so the pages are mapped (and locked) before the loop runs.
__attribute__((noinline)) void prefault_stack(std::size_t bytes) {
  constexpr std::size_t chunk = 16 * 1024;
  if (bytes == 0) return;
  volatile unsigned char buffer[chunk];
  std::memset(const_cast<unsigned char*>(buffer), 0, chunk);
  if (bytes > chunk) prefault_stack(bytes - chunk);
}

}  // namespace

void lock_memory(bool wanted, Report& r) {
  if (!wanted) {
    note(r, "memory not locked (lock_memory: false)");
    return;
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    r.memory_locked = true;
    note(r, "memory locked");
  } else {
    note(r, std::string("mlockall failed (") + std::strerror(errno) + "): running with pageable memory");
  }
}

void configure_thread(const ThreadSettings& s, Report& r) {
  if (s.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(s.cpu, &set);
    const int err = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (err == 0) {
      r.pinned = true;
      note(r, "pinned to CPU " + std::to_string(s.cpu));
    } else {
      note(r, "could not pin to CPU " + std::to_string(s.cpu) + " (" + std::strerror(err) + ")");
    }
  }
  sched_param param{};
  param.sched_priority = s.priority;
  // Priority 0 asks for SCHED_OTHER on purpose: a machine where the loop must not starve others on its only
  // CPU (the simulated robot in the single-CPU user-mode Linux test guest).
  const int err = s.priority == 0 ? 0 : pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (s.priority == 0) {
    note(r, "SCHED_OTHER (priority 0), timing is not real-time");
  } else if (err == 0) {
    r.fifo = true;
    note(r, "SCHED_FIFO priority " + std::to_string(s.priority));
  } else {
    note(r, std::string("SCHED_FIFO not permitted (") + std::strerror(err) +
                "): running with SCHED_OTHER, timing is not real-time");
  }
  prefault_stack(s.prefault_stack_bytes);
}

Report make_process_realtime(int priority) {
  Report r;
  configure_thread({.priority = priority}, r);
  lock_memory(true, r);
  return r;
}

}  // namespace ildvs::rt
