#include "rt_setup.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace ildvs::controld {
namespace {

void note(RtReport& r, const std::string& s) {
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

void lock_memory(const RtConfig& config, RtReport& r) {
  if (!config.lock_memory) {
    note(r, "memory not locked (rt.lock_memory: false)");
    return;
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    r.memory_locked = true;
    note(r, "memory locked");
  } else {
    note(r, std::string("mlockall failed (") + std::strerror(errno) + "): running with pageable memory");
  }
}

void configure_rt_thread(const RtConfig& config, RtReport& r) {
  if (config.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(config.cpu, &set);
    const int err = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (err == 0) {
      r.pinned = true;
      note(r, "pinned to CPU " + std::to_string(config.cpu));
    } else {
      note(r, "could not pin to CPU " + std::to_string(config.cpu) + " (" + std::strerror(err) + ")");
    }
  }
  sched_param param{};
  param.sched_priority = config.priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (err == 0) {
    r.fifo = true;
    note(r, "SCHED_FIFO priority " + std::to_string(config.priority));
  } else {
    note(r, std::string("SCHED_FIFO not permitted (") + std::strerror(err) +
                "): running with SCHED_OTHER, timing is not real-time");
  }
  prefault_stack(static_cast<std::size_t>(config.prefault_stack_kib) * 1024);
}

}  // namespace ildvs::controld
