#include "bus/pose_protocol.hpp"

#include <cmath>

#include "bus/bit_packing.hpp"
#include "bus/e2e.hpp"
#include "core/so3.hpp"

namespace ildvs::bus::pose {
namespace {

bool quantise(double value, double scale, unsigned bits, std::int64_t& out) {
  if (!std::isfinite(value)) return false;
  const double q = std::round(value / scale);
  if (q < static_cast<double>(signed_field_min(bits)) || q > static_cast<double>(signed_field_max(bits))) {
    return false;
  }
  out = static_cast<std::int64_t>(q);
  return true;
}

bool put_vector(CanFrame& f, const Eigen::Vector3d& v, unsigned start, unsigned bits, double scale) {
  for (int i = 0; i < 3; ++i) {
    std::int64_t q = 0;
    if (!quantise(v(i), scale, bits, q)) return false;
    put_bits(f.data, start + static_cast<unsigned>(i) * bits, bits, static_cast<std::uint64_t>(q));
  }
  return true;
}

Eigen::Vector3d get_vector(const CanFrame& f, unsigned start, unsigned bits, double scale) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    v(i) =
        static_cast<double>(get_signed_bits(f.data, start + static_cast<unsigned>(i) * bits, bits)) * scale;
  }
  return v;
}

}  // namespace

bool encode_pose(const Pose& pose, Direction direction, bool fd, std::uint8_t counter, bool enable,
                 PoseFrames& out) {
  out.count = 0;
  const bool target = direction == Direction::target;
  if (!pose.orientation.coeffs().allFinite() || pose.orientation.norm() < 0.5) return false;
  const Eigen::Vector3d phi = rotation_vector(pose.orientation.normalized());
  if (fd) {
    CanFrame f = blank_frame(target ? kTargetFdId : kMeasuredFdId, kFdLength, true);
    if (!put_vector(f, pose.position, 32, 32, kFdPositionScale)) return false;
    if (!put_vector(f, phi, 128, 32, kFdRotationScale)) return false;
    if (target) put_bits(f.data, kEnableBit, 1, enable ? 1 : 0);
    e2e_protect(f, counter);
    out.frames[0] = f;
    out.count = 1;
    return true;
  }
  CanFrame p = blank_frame(target ? kTargetPositionId : kMeasuredPositionId, 8, false);
  CanFrame o = blank_frame(target ? kTargetOrientationId : kMeasuredOrientationId, 8, false);
  if (!put_vector(p, pose.position, kClassicFieldStart, kClassicFieldBits, kClassicPositionScale))
    return false;
  if (!put_vector(o, phi, kClassicFieldStart, kClassicFieldBits, kClassicRotationScale)) return false;
  if (target) put_bits(p.data, kEnableBit, 1, enable ? 1 : 0);
  e2e_protect(p, counter);
  e2e_protect(o, counter);
  out.frames[0] = p;
  out.frames[1] = o;
  out.count = 2;
  return true;
}

Eigen::Vector3d decode_position(const CanFrame& f) {
  return get_vector(f, kClassicFieldStart, kClassicFieldBits, kClassicPositionScale);
}

Eigen::Quaterniond decode_orientation(const CanFrame& f) {
  return from_rotation_vector(get_vector(f, kClassicFieldStart, kClassicFieldBits, kClassicRotationScale));
}

Pose decode_pose_fd(const CanFrame& f) {
  Pose p;
  p.position = get_vector(f, 32, 32, kFdPositionScale);
  p.orientation = from_rotation_vector(get_vector(f, 128, 32, kFdRotationScale));
  return p;
}

bool decode_enable(const CanFrame& f) {
  return get_bits(f.data, kEnableBit, 1) != 0;
}

CanFrame encode_status(const Status& s, std::uint8_t counter) {
  CanFrame f = blank_frame(kStatusId, 8, false);
  put_bits(f.data, 12, 4, static_cast<std::uint8_t>(s.state));
  put_bits(f.data, 16, 16, s.fault_bits);
  put_bits(f.data, 32, 4, s.last_command_counter);
  put_bits(f.data, 40, 8, s.rejected_commands);
  e2e_protect(f, counter);
  return f;
}

Status decode_status(const CanFrame& f) {
  Status s;
  const auto state = get_bits(f.data, 12, 4);
  s.state = state <= 3 ? static_cast<RobotState>(state) : RobotState::fault;
  s.fault_bits = static_cast<std::uint16_t>(get_bits(f.data, 16, 16));
  s.last_command_counter = static_cast<std::uint8_t>(get_bits(f.data, 32, 4));
  s.rejected_commands = static_cast<std::uint8_t>(get_bits(f.data, 40, 8));
  return s;
}

std::optional<FeedbackAssembler::Result> FeedbackAssembler::add(const CanFrame& f) {
  std::uint8_t bit = 0;
  if (fd_ && f.id == kMeasuredFdId && f.len == kFdLength) {
    bit = 1;
  } else if (!fd_ && f.id == kMeasuredPositionId && f.len == 8) {
    bit = 1;
  } else if (!fd_ && f.id == kMeasuredOrientationId && f.len == 8) {
    bit = 2;
  } else if (f.id == kStatusId && f.len == 8) {
    bit = 4;
  } else {
    return std::nullopt;
  }
  const std::uint8_t counter = e2e_counter(f);
  if (!active_ || counter != counter_) {
    if (active_ && have_ != 0) ++incomplete_;
    active_ = true;
    counter_ = counter;
    have_ = 0;
  }
  if (bit == 1) {
    if (fd_) {
      partial_.measured = decode_pose_fd(f);
    } else {
      partial_.measured.position = decode_position(f);
    }
  } else if (bit == 2) {
    partial_.measured.orientation = decode_orientation(f);
  } else {
    partial_.status = decode_status(f);
  }
  have_ = static_cast<std::uint8_t>(have_ | bit);
  const std::uint8_t complete = fd_ ? 5 : 7;
  if (have_ != complete) return std::nullopt;
  partial_.counter = counter;
  active_ = false;
  have_ = 0;
  return partial_;
}

void FeedbackAssembler::reset() {
  active_ = false;
  have_ = 0;
}

}  // namespace ildvs::bus::pose
