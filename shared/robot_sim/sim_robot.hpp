// A simulated robot on the bus: it reacts to the controller's frames (targets, SYNC, NMT) and answers the way
// the real arm would (measured pose or TPDOs, status, heartbeat), integrating the targets with first-order
// dynamics and its own limits. Fault injection reproduces what a real bus and robot do wrong. No I/O: the
// caller moves frames between the robot and a transport (tools/simrobot) or an in-process fake bus (tests).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "bus/bus_settings.hpp"
#include "bus/can_frame.hpp"
#include "core/types.hpp"

namespace ildvs::robot_sim {

struct FaultInjection {
  std::uint32_t drop_feedback_every = 0;     // skip the feedback of every Nth cycle (0: never)
  std::uint32_t corrupt_counter_every = 0;   // pose mode: skip a counter value in every Nth cycle's feedback
  std::uint32_t corrupt_checksum_every = 0;  // pose mode: a wrong CRC in every Nth cycle's feedback
  bool silent = false;                       // send nothing at all (feedback, heartbeat): a dead robot
};

struct SimStats {
  std::uint64_t syncs = 0;     // SYNCs seen while able to act on them
  std::uint64_t commands = 0;  // complete, valid command sets applied
  std::uint64_t command_gaps =
      0;                       // command counter values missing between consecutive commands (lost frames)
  std::uint64_t rejected = 0;  // command frames refused (CRC, malformed)
  std::uint64_t missing_commands = 0;  // SYNCs without a complete command set since the previous SYNC
  std::uint64_t feedback_sets = 0;     // feedback sets sent
  std::uint64_t heartbeats = 0;
};

struct Dynamics {
  double time_constant_s = 0.01;      // first-order response to a step in the target
  double max_linear_velocity = 1.0;   // m/s (pose mode)
  double max_angular_velocity = 2.0;  // rad/s (pose mode); joint mode uses the chain's joint limits
};

class SimRobot {
 public:
  virtual ~SimRobot() = default;
  // One frame from the bus; frames to send are appended to `out`.
  virtual void on_frame(const bus::CanFrame& frame, std::vector<bus::CanFrame>& out) = 0;
  // Time passes (heartbeats); call at least every few ms.
  virtual void tick(std::int64_t now_ns, std::vector<bus::CanFrame>& out) = 0;
  // The measured end-effector pose (base frame).
  virtual Pose pose() const = 0;
  const SimStats& stats() const { return stats_; }
  FaultInjection& faults() { return faults_; }

 protected:
  bool drop_this_cycle(std::uint64_t cycle) const;
  bool every(std::uint32_t n, std::uint64_t cycle) const { return n != 0 && cycle % n == n - 1; }
  // Heartbeat producer: true when one is due at `now_ns` (and schedules the next).
  bool heartbeat_due(std::int64_t now_ns);

  SimStats stats_;
  FaultInjection faults_;
  std::int64_t heartbeat_period_ns_ = 100'000'000;

 private:
  std::int64_t next_heartbeat_ns_ = 0;
};

struct SimSettings {
  bus::BusSettings
      bus;  // protocol, FD, node ids, chain, counts per rad: the same section the controller reads
  double cycle_s = 1e-3;  // the integration step per SYNC
  Dynamics dynamics;
  std::optional<Pose> initial;  // pose mode: start here instead of the Panda's ready pose
};

// The robot for settings.bus.protocol, starting at the chain's ready pose (joint mode) or its pose (pose
// mode).
std::unique_ptr<SimRobot> make_sim_robot(const SimSettings& settings);

}  // namespace ildvs::robot_sim
