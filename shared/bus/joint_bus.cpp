#include "bus/joint_bus.hpp"

#include <cmath>
#include <limits>

#include "bus/emcy.hpp"
#include "kinematics/ik.hpp"

namespace ildvs::bus {
namespace {
constexpr int kPollBudget = 256;
}  // namespace

JointBus::JointBus(FrameTransport& transport, const BusSettings& settings, clock::ClockFn clock)
    : link_(transport), settings_(settings), clock_(clock), n_(settings.joint.chain.dof()) {
  for (int i = 0; i < n_; ++i)
    drives_[i].node = settings_.joint.node_ids[i];
  q_actual_.setZero(n_);
  q_target_.setZero(n_);
}

std::int32_t JointBus::to_counts(double q) const noexcept {
  const double c = std::round(q * settings_.joint.counts_per_rad);
  constexpr double lo = std::numeric_limits<std::int32_t>::min(),
                   hi = std::numeric_limits<std::int32_t>::max();
  return static_cast<std::int32_t>(std::fmin(std::fmax(c, lo), hi));
}

bool JointBus::all_enabled() const noexcept {
  for (int i = 0; i < n_; ++i) {
    if (!drives_[i].seen ||
        canopen::drive_state(drives_[i].statusword) != canopen::DriveState::operation_enabled) {
      return false;
    }
  }
  return true;
}

bool JointBus::send(const RobotCommand& command) noexcept {
  const std::int64_t now = clock_();
  bool ok = true;
  if (!started_) {
    started_ = true;
    start_ns_ = now;
    last_feedback_ns_ = now;
    for (int i = 0; i < n_; ++i)
      drives_[i].heartbeat_seen = false;
    ok = link_.send(canopen::encode_nmt(canopen::NmtCommand::start, 0)) && ok;
  }

  const bool enabled = all_enabled();
  if (!enabled) {
    // Until every drive follows, targets are where the joints are: nothing jumps when a drive becomes
    // enabled.
    q_target_ = q_actual_;
    target_valid_ = false;
  } else if (!target_valid_) {
    q_target_ = q_actual_;
    target_valid_ = true;
  } else if (command.enabled) {
    const auto ik = kinematics::track_ik(settings_.joint.chain, command.target, q_target_,
                                         1.0 / settings_.cycle_rate_hz, settings_.joint.ik);
    if (!ik.q.allFinite() || ik.position_error > settings_.joint.max_tracking_error_m ||
        ik.orientation_error > settings_.joint.max_tracking_error_rad) {
      // Unreachable within the limits (or a jump no velocity limit allows): hold and report.
      link_.raise(bus_fault_command_rejected);
      link_.count_error();
      ok = false;
    } else {
      q_target_ = ik.q;
    }
  }

  for (int i = 0; i < n_; ++i) {
    const auto state = canopen::drive_state(drives_[i].statusword);
    std::uint16_t control = canopen::controlword_towards_enabled(state);
    if (!drives_[i].seen) control = canopen::kControlShutdown;
    if (state == canopen::DriveState::fault && fault_reset_) control = canopen::kControlFaultReset;
    const canopen::Rpdo1 pdo{control, to_counts(q_target_(i))};
    ok = link_.send(canopen::encode_rpdo1(drives_[i].node, pdo, settings_.can_fd)) && ok;
  }
  fault_reset_ = false;
  sync_counter_ = canopen::next_sync_counter(sync_counter_);
  ok = link_.send(canopen::encode_sync(sync_counter_)) && ok;
  return ok;
}

int JointBus::index_of_tpdo(const CanFrame& f) const noexcept {
  if (f.id <= canopen::kTpdo1Base || f.id > canopen::kTpdo1Base + canopen::kMaxNodeId) return -1;
  for (int i = 0; i < n_; ++i) {
    if (f.id == canopen::kTpdo1Base + drives_[i].node) return i;
  }
  return -1;
}

bool JointBus::poll(RobotFeedback& out) noexcept {
  bool fresh = false;
  CanFrame f;
  int read = 0;
  const std::uint32_t all = (1u << n_) - 1u;
  for (; read < kPollBudget && link_.receive(f); ++read) {
    if (const int i = index_of_tpdo(f); i >= 0) {
      const auto pdo = canopen::decode_tpdo1(f, drives_[i].node);
      if (!pdo) continue;
      drives_[i].statusword = pdo->statusword;
      drives_[i].seen = true;
      q_actual_(i) = pdo->position_actual / settings_.joint.counts_per_rad;
      if (canopen::drive_state(pdo->statusword) == canopen::DriveState::fault)
        link_.raise(bus_fault_robot_emergency);
      if (updated_mask_ & (1u << i))
        link_.count_error();  // a drive answered twice before the others: a set is lost
      updated_mask_ |= 1u << i;
      if (updated_mask_ == all) {
        updated_mask_ = 0;
        out.sequence = ++feedback_sequence_;
        out.stamp_ns = f.stamp_ns;
        out.measured = kinematics::forward_kinematics(settings_.joint.chain, q_actual_);
        std::uint32_t status = 0;
        for (int j = 0; j < n_; ++j) {
          const auto s = canopen::drive_state(drives_[j].statusword);
          if (s == canopen::DriveState::operation_enabled) status |= 1u << j;
          if (s == canopen::DriveState::fault) status |= 1u << (8 + j);
        }
        out.robot_status = status;
        last_feedback_ns_ = f.stamp_ns;
        fresh = true;
      }
      continue;
    }
    if (const auto e = canopen::decode_emergency(f)) {
      if (canopen::emergency_is_error(e->error_code)) {
        link_.raise(bus_fault_robot_emergency);
        link_.set_emergency(e->node, e->error_code);
      }
      continue;
    }
    for (int i = 0; i < n_; ++i) {
      if (const auto hb = canopen::decode_heartbeat(f, drives_[i].node)) {
        drives_[i].last_heartbeat_ns = f.stamp_ns;
        drives_[i].heartbeat_seen = true;
        // A boot-up message after start: the drive rebooted and lost its NMT and CiA 402 state.
        if (*hb == canopen::NmtState::boot_up && drives_[i].seen) link_.raise(bus_fault_heartbeat_lost);
        break;
      }
    }
  }
  // With the budget used up, frames are still queued (a backlog after a scheduling stall): the robot is not
  // silent, and the frames that would renew the timeouts have not been read yet. Judge timeouts once caught
  // up.
  if (read < kPollBudget) check_timeouts(clock_());
  return fresh;
}

void JointBus::check_timeouts(std::int64_t now) noexcept {
  if (!started_) return;
  if (now - last_feedback_ns_ > settings_.feedback_timeout_ns) link_.raise(bus_fault_feedback_timeout);
  for (int i = 0; i < n_; ++i) {
    const std::int64_t last = drives_[i].heartbeat_seen ? drives_[i].last_heartbeat_ns : start_ns_;
    if (now - last > settings_.heartbeat_timeout_ns) link_.raise(bus_fault_heartbeat_lost);
  }
}

void JointBus::reset() noexcept {
  link_.clear_faults();
  updated_mask_ = 0;
  fault_reset_ = true;
  started_ = false;  // NMT start again: a rebooted drive needs it
}

}  // namespace ildvs::bus
