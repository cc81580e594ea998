// The hardware-bus adapter interface the control loop calls every cycle (ros2_control's split: the controller
// knows this interface, never a transport). Backends: a loopback robot for tests, SocketCAN and a UDP
// transport carrying the same frames (pose mode and CiA 402 joint mode).
//
// Every method is called from the RT thread: implementations must not allocate, lock, log or block; the only
// system calls allowed are the non-blocking bus write and read.
#pragma once

#include <cstdint>

#include "core/types.hpp"

namespace ildvs::bus {

// What the controller asks of the robot this cycle: a Cartesian end-effector target (base frame). Joint-mode
// backends turn it into joint targets with their own inverse kinematics.
struct RobotCommand {
  std::uint64_t sequence = 0;           // increments every cycle
  std::int64_t stamp_ns = 0;            // CLOCK_MONOTONIC when the command was made
  Pose target;                          // base_T_ee target for this cycle
  Twist velocity_base = Twist::Zero();  // the gated end-effector base twist that produced the target
  bool enabled = false;                 // false: hold position (no motion), e.g. idle or fault
};

// What the robot reported most recently.
struct RobotFeedback {
  std::uint64_t sequence = 0;      // the robot's own counter
  std::int64_t stamp_ns = 0;       // CLOCK_MONOTONIC at reception
  Pose measured;                   // measured base_T_ee
  std::uint32_t robot_status = 0;  // backend-specific status bits (e.g. CiA 402 statusword)
};

// Bus and robot faults; a backend sets the bits, the daemon's state machine turns any of them into a latched
// fault.
enum BusFault : std::uint32_t {
  bus_fault_none = 0,
  bus_fault_bus_off = 1u << 0,
  bus_fault_error_passive = 1u << 1,
  bus_fault_tx_overflow = 1u << 2,       // ENOBUFS / queue full
  bus_fault_counter_error = 1u << 3,     // rolling counter from the robot out of sequence
  bus_fault_checksum_error = 1u << 4,    // corrupt frame from the robot
  bus_fault_robot_emergency = 1u << 5,   // EMCY or robot-side error state
  bus_fault_heartbeat_lost = 1u << 6,    // the robot's heartbeat stopped
  bus_fault_io_error = 1u << 7,          // any other socket error
  bus_fault_feedback_timeout = 1u << 8,  // no complete feedback within the configured time
  // The target cannot be sent: out of the frame's range, or (joint mode) unreachable for the inverse
  // kinematics within the joint limits.
  bus_fault_command_rejected = 1u << 9,
};

struct BusHealth {
  std::uint32_t faults = bus_fault_none;  // BusFault bits, latched by the backend until reset()
  std::uint64_t frames_sent = 0;
  std::uint64_t frames_received = 0;
  std::uint64_t errors = 0;           // error frames and failed writes
  std::uint64_t foreign_dropped = 0;  // UDP datagrams from anyone but the robot, dropped unread
  std::uint16_t emergency_code = 0;   // last CANopen EMCY error code received (bus/emcy.hpp describes it)
  std::uint8_t emergency_node = 0;    // the node that sent it (0: none)
};

class RobotBus {
 public:
  virtual ~RobotBus() = default;

  // Sends this cycle's command. Non-blocking; false when it could not be queued (the reason is in health()).
  virtual bool send(const RobotCommand& command) noexcept = 0;
  // Reads everything pending on the bus; true and fills `out` when new feedback arrived since the last call.
  virtual bool poll(RobotFeedback& out) noexcept = 0;
  virtual BusHealth health() const noexcept = 0;
  // Clears latched faults (an operator's reset); not called from the RT thread while servoing.
  virtual void reset() noexcept = 0;
};

}  // namespace ildvs::bus
