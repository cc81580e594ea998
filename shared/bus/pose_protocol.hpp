// Pose mode (docs/design.md §4.2): the controller sends the end-effector target (base frame) every cycle,
// then a SYNC; the robot applies the target on the SYNC and answers with its measured pose and a status
// frame; it produces a heartbeat. Every pose and status frame carries the E2E CRC and rolling counter
// (bus/e2e.hpp); the frames of one cycle share one counter value. config/ildvs.dbc is the byte-level
// description; tests check the two agree.
//
// Classic CAN: position and orientation need two 8-byte frames each (17-bit fields: 20 µm and 50 µrad
// resolution, ±1.31 m and ±3.28 rad). CAN FD: one 32-byte frame (32-bit fields: 1 µm and 1 µrad).
// Orientation travels as a rotation vector θ·axis (θ ∈ [0, π]) of base_R_ee.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "bus/can_frame.hpp"
#include "core/types.hpp"

namespace ildvs::bus::pose {

inline constexpr std::uint32_t kTargetPositionId = 0x100;     // classic, controller → robot
inline constexpr std::uint32_t kTargetOrientationId = 0x101;  // classic
inline constexpr std::uint32_t kTargetFdId = 0x102;           // FD, position and orientation
inline constexpr std::uint32_t kMeasuredPositionId = 0x110;   // classic, robot → controller
inline constexpr std::uint32_t kMeasuredOrientationId = 0x111;
inline constexpr std::uint32_t kMeasuredFdId = 0x112;
inline constexpr std::uint32_t kStatusId = 0x113;
// SYNC and heartbeat use the CANopen frames (0x080 with counter, 0x700 + robot node).

inline constexpr double kClassicPositionScale = 2e-5;  // m per bit
inline constexpr double kClassicRotationScale = 5e-5;  // rad per bit
inline constexpr unsigned kClassicFieldBits = 17;
inline constexpr unsigned kClassicFieldStart = 13;  // x at 13, y at 30, z at 47
inline constexpr unsigned kEnableBit = 12;          // in target frames: 1 = follow the target, 0 = hold
inline constexpr double kFdPositionScale = 1e-6;
inline constexpr double kFdRotationScale = 1e-6;
inline constexpr std::uint8_t kFdLength = 32;

enum class Direction : std::uint8_t { target, measured };

// The frames of one pose: two classic frames or one FD frame.
struct PoseFrames {
  std::array<CanFrame, 2> frames{};
  std::uint8_t count = 0;
};

// Encodes a pose. false (and no frames) when a value is not finite or outside the frame's range. `enable` is
// only carried by target frames.
bool encode_pose(const Pose& pose, Direction direction, bool fd, std::uint8_t counter, bool enable,
                 PoseFrames& out);

// Field decoders (no CRC or counter check: the receiver does those first).
Eigen::Vector3d decode_position(const CanFrame& classic_position_frame);
Eigen::Quaterniond decode_orientation(const CanFrame& classic_orientation_frame);
Pose decode_pose_fd(const CanFrame& fd_frame);
bool decode_enable(const CanFrame& target_frame);

// The robot's state in the status frame.
enum class RobotState : std::uint8_t { standby = 0, holding = 1, following = 2, fault = 3 };

struct Status {
  RobotState state = RobotState::standby;
  std::uint16_t fault_bits = 0;           // robot-specific reasons; non-zero with state fault
  std::uint8_t last_command_counter = 0;  // counter of the last target the robot applied
  std::uint8_t rejected_commands = 0;  // saturating count of target frames the robot refused (CRC, counter)
};

CanFrame encode_status(const Status& s, std::uint8_t counter);
Status decode_status(const CanFrame& f);

// Frames of one feedback cycle, put together by counter: classic needs position + orientation + status, FD
// needs pose + status. Frames from a new counter value discard an incomplete set (counted as incomplete).
class FeedbackAssembler {
 public:
  struct Result {
    Pose measured;
    Status status;
    std::uint8_t counter = 0;
  };
  explicit FeedbackAssembler(bool fd) : fd_(fd) {}
  // Feed a frame whose CRC has been checked. Returns the complete set when this frame completed one.
  std::optional<Result> add(const CanFrame& f);
  void reset();
  std::uint64_t incomplete_sets() const { return incomplete_; }

 private:
  bool fd_;
  bool active_ = false;
  std::uint8_t counter_ = 0;
  std::uint8_t have_ = 0;  // bit 0 position (or FD pose), bit 1 orientation, bit 2 status
  Result partial_;
  std::uint64_t incomplete_ = 0;
};

}  // namespace ildvs::bus::pose
