#include "supervisor.hpp"

namespace ildvs::controld {

bool Supervisor::check(std::uint64_t heartbeat, const std::string& status) {
  const bool advanced = heartbeat != last_heartbeat_;
  last_heartbeat_ = heartbeat;
  if (advanced) {
    stalled_ = false;
    notify_("WATCHDOG=1\nSTATUS=" + status);
    return true;
  }
  // Not fed: systemd's WatchdogSec runs out and it restarts the service.
  stalled_ = true;
  notify_("STATUS=control loop stalled (heartbeat " + std::to_string(heartbeat) + " not advancing)");
  return false;
}

}  // namespace ildvs::controld
