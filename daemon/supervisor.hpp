// The systemd side of the watchdog (docs/design.md §5): WATCHDOG=1 is sent only while the RT thread's
// heartbeat advances, so a stuck control loop makes systemd restart the service even though the process is
// alive. The notifier is sd_notify in the daemon and a recording function in tests.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace ildvs::controld {

class Supervisor {
 public:
  using Notifier = std::function<void(const std::string& message)>;
  explicit Supervisor(Notifier notify) : notify_(std::move(notify)) {}

  // One supervision tick: feeds the watchdog when the heartbeat moved since the last tick (0: the loop has
  // not run yet) and always updates STATUS. Returns true when it fed the watchdog.
  bool check(std::uint64_t heartbeat, const std::string& status);
  void ready(const std::string& status) { notify_("READY=1\nSTATUS=" + status); }
  void stopping() { notify_("STOPPING=1\nSTATUS=stopping: decelerating to rest"); }
  bool stalled() const { return stalled_; }

 private:
  Notifier notify_;
  std::uint64_t last_heartbeat_ = 0;
  bool stalled_ = false;
};

}  // namespace ildvs::controld
