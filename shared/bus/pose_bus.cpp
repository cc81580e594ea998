#include "bus/pose_bus.hpp"

#include "bus/canopen.hpp"

namespace ildvs::bus {
namespace {
// Frames read per poll(): far more than a cycle's feedback, few enough that a flooded bus cannot hold the RT
// thread (the rest waits for the next cycle).
constexpr int kPollBudget = 256;
}  // namespace

PoseBus::PoseBus(FrameTransport& transport, const BusSettings& settings, clock::ClockFn clock)
    : link_(transport), settings_(settings), clock_(clock), assembler_(settings.can_fd) {}

bool PoseBus::send(const RobotCommand& command) noexcept {
  const std::int64_t now = clock_();
  if (!started_) {
    started_ = true;
    last_feedback_ns_ = now;
    last_heartbeat_ns_ = now;
  }
  pose::PoseFrames frames;
  if (!pose::encode_pose(command.target, pose::Direction::target, settings_.can_fd, command_counter_,
                         command.enabled, frames)) {
    link_.raise(bus_fault_command_rejected);
    link_.count_error();
    return false;
  }
  bool ok = true;
  for (std::uint8_t i = 0; i < frames.count; ++i)
    ok = link_.send(frames.frames[i]) && ok;
  sync_counter_ = canopen::next_sync_counter(sync_counter_);
  ok = link_.send(canopen::encode_sync(sync_counter_)) && ok;
  command_counter_ = static_cast<std::uint8_t>((command_counter_ + 1) & 0x0F);
  return ok;
}

bool PoseBus::poll(RobotFeedback& out) noexcept {
  bool fresh = false;
  CanFrame f;
  int read = 0;
  for (; read < kPollBudget && link_.receive(f); ++read) {
    if (canopen::decode_heartbeat(f, settings_.pose.robot_node)) {
      last_heartbeat_ns_ = f.stamp_ns;
      continue;
    }
    const bool feedback_frame = f.id == pose::kMeasuredPositionId || f.id == pose::kMeasuredOrientationId ||
                                f.id == pose::kMeasuredFdId || f.id == pose::kStatusId;
    if (!feedback_frame) continue;
    if (!e2e_crc_ok(f)) {
      link_.raise(bus_fault_checksum_error);
      link_.count_error();
      continue;
    }
    const auto set = assembler_.add(f);
    if (!set) continue;
    const auto counter = feedback_counter_.check(set->counter);
    std::uint64_t advance = 1;
    if (counter == CounterCheck::Result::skipped || counter == CounterCheck::Result::repeated) {
      link_.raise(bus_fault_counter_error);
      link_.count_error();
      advance += feedback_counter_.missed();
    }
    if (set->status.state == pose::RobotState::fault) link_.raise(bus_fault_robot_emergency);
    feedback_sequence_ += advance;
    out.sequence = feedback_sequence_;
    out.stamp_ns = f.stamp_ns;
    out.measured = set->measured;
    out.robot_status = static_cast<std::uint32_t>(set->status.state) |
                       static_cast<std::uint32_t>(set->status.last_command_counter) << 4 |
                       static_cast<std::uint32_t>(set->status.fault_bits) << 16;
    last_feedback_ns_ = f.stamp_ns;
    fresh = true;
  }
  // With the budget used up, frames are still queued (a backlog after a scheduling stall): the robot is not
  // silent, and the frames that would renew the timeouts have not been read yet. Judge timeouts once caught
  // up.
  if (read < kPollBudget) check_timeouts(clock_());
  return fresh;
}

void PoseBus::check_timeouts(std::int64_t now) noexcept {
  if (!started_) return;
  if (now - last_feedback_ns_ > settings_.feedback_timeout_ns) link_.raise(bus_fault_feedback_timeout);
  if (now - last_heartbeat_ns_ > settings_.heartbeat_timeout_ns) link_.raise(bus_fault_heartbeat_lost);
}

void PoseBus::reset() noexcept {
  link_.clear_faults();
  assembler_.reset();
  feedback_counter_.reset();
  // Timeouts restart from now: a reset gives the robot one timeout to answer again.
  started_ = false;
}

}  // namespace ildvs::bus
