// The robot's recent measured poses, stamped, for looking up where the camera was when a frame was captured
// (the feature prediction of the controller, core/feature_transport.hpp). A ring that allocates once, at
// construction: push() and at() allocate nothing, lock nothing and never throw, so the RT thread owns it.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/types.hpp"

namespace ildvs::control {

class PoseHistory {
 public:
  // capacity: poses held; at one per control period it spans capacity periods.
  explicit PoseHistory(std::size_t capacity) : stamps_(capacity, 0), poses_(capacity) {}

  // Stamps must increase; a pose not newer than the newest held is ignored (a repeated feedback).
  void push(std::int64_t stamp_ns, const Pose& pose) noexcept {
    if (stamps_.empty() || (count_ > 0 && stamp_ns <= newest_stamp())) return;
    head_ = (head_ + 1) % stamps_.size();
    stamps_[head_] = stamp_ns;
    poses_[head_] = pose;
    if (count_ < stamps_.size()) ++count_;
  }

  // The pose at stamp_ns, interpolated between the two held poses around it (linear in position, slerp in
  // orientation). A stamp up to `forward_ns` after the newest gives the newest (feedback arrives once a
  // period, so "now" is usually a little ahead of it). nullopt when the stamp is older than the oldest held
  // pose or further ahead: the history does not know where the robot was then.
  std::optional<Pose> at(std::int64_t stamp_ns, std::int64_t forward_ns) const noexcept {
    if (count_ == 0) return std::nullopt;
    if (stamp_ns >= newest_stamp()) {
      if (stamp_ns - newest_stamp() > forward_ns) return std::nullopt;
      return poses_[head_];
    }
    if (stamp_ns < stamps_[index(count_ - 1)]) return std::nullopt;
    // Binary search over ages 0 (newest) .. count_−1 (oldest) for the newest pose not after stamp_ns.
    std::size_t lo = 0, hi = count_ - 1;  // stamps_[index(hi)] <= stamp_ns < stamps_[index(0)]
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      if (stamps_[index(mid)] <= stamp_ns) {
        hi = mid;
      } else {
        lo = mid;
      }
    }
    const std::size_t before = index(hi), after = index(hi - 1);
    const double t = static_cast<double>(stamp_ns - stamps_[before]) /
                     static_cast<double>(stamps_[after] - stamps_[before]);
    Pose p;
    p.position = (1.0 - t) * poses_[before].position + t * poses_[after].position;
    p.orientation = poses_[before].orientation.slerp(t, poses_[after].orientation);
    return p;
  }

  void clear() noexcept { count_ = 0; }
  std::size_t size() const { return count_; }
  std::size_t capacity() const { return stamps_.size(); }

 private:
  std::int64_t newest_stamp() const { return stamps_[head_]; }
  // Storage index of the pose `age` pushes before the newest.
  std::size_t index(std::size_t age) const { return (head_ + stamps_.size() - age) % stamps_.size(); }

  std::vector<std::int64_t> stamps_;
  std::vector<Pose> poses_;
  std::size_t head_ = 0;
  std::size_t count_ = 0;
};

}  // namespace ildvs::control
