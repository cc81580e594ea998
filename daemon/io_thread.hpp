// The thread of one of the daemon's DDS edges (dds_io.hpp): started once, stopped by a flag its loop polls.
// A loop that throws cannot recover: its error is logged and the daemon shuts down through the gate.
#pragma once

#include <atomic>
#include <cstdio>
#include <exception>
#include <functional>
#include <thread>

#include "channels.hpp"

namespace ildvs::controld {

class IoThread {
 public:
  ~IoThread() { join(); }

  // Runs `loop` on a new thread. An exception from it is logged ("ildvs-controld: <what> failed: ...") and
  // ends the daemon: `on_failure` first, then io_failed and shutdown_requested.
  void start(const char* what, Channels& channels, std::function<void()> loop,
             std::function<void()> on_failure = {}) {
    thread_ = std::thread([what, &channels, loop = std::move(loop), on_failure = std::move(on_failure)] {
      try {
        loop();
      } catch (const std::exception& e) {
        std::fprintf(stderr, "ildvs-controld: %s failed: %s\n", what, e.what());
        if (on_failure) on_failure();
        channels.io_failed.store(true);
        channels.shutdown_requested.store(true);
      }
    });
  }
  void request_stop() { stop_.store(true); }
  bool stop_requested() const { return stop_.load(); }
  void join() {
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace ildvs::controld
