// Fixed-capacity moving average over the last `window` samples of a small vector, with reset.
// Storage is inline, so a filter can live inside the RT loop or the perception pipeline without allocating.
// A window outside 1..Capacity is refused with a Status (set_window), so the core never throws; callers that
// read the window from a config report the error there.
#pragma once

#include <array>
#include <cstddef>

#include "core/types.hpp"

namespace ildvs {

template <int Dim, std::size_t Capacity>
class MovingAverage {
  static_assert(Dim > 0 && Capacity > 0);

 public:
  using Vector = Eigen::Matrix<double, Dim, 1>;
  static constexpr std::size_t capacity = Capacity;

  static constexpr bool is_valid_window(std::size_t window) { return window >= 1 && window <= Capacity; }

  // Averages the last Capacity samples until set_window says otherwise.
  MovingAverage() { reset(); }

  // window: how many of the latest samples are averaged. Empties the filter. Status::invalid_parameters,
  // leaving the filter as it was, unless is_valid_window(window).
  [[nodiscard]] Status set_window(std::size_t window) {
    if (!is_valid_window(window)) return Status::invalid_parameters;
    window_ = window;
    reset();
    return Status::ok;
  }

  // Adds a sample, dropping the oldest once `window` samples are held.
  void push(const Vector& x) {
    if (count_ == window_) {
      sum_ -= samples_[head_];
    } else {
      ++count_;
    }
    samples_[head_] = x;
    sum_ += x;
    head_ = (head_ + 1) % window_;
    // A running sum drifts by rounding; re-sum exactly once per full turn of the ring (O(window) every window
    // pushes, so still O(1) amortised).
    if (head_ == 0) resum();
  }

  // Mean of the held samples; zero when empty.
  Vector mean() const {
    return count_ == 0 ? Vector::Zero().eval() : (sum_ / static_cast<double>(count_)).eval();
  }

  std::size_t size() const { return count_; }
  std::size_t window() const { return window_; }
  bool empty() const { return count_ == 0; }
  bool full() const { return count_ == window_; }

  void reset() {
    head_ = 0;
    count_ = 0;
    sum_.setZero();
  }

 private:
  void resum() {
    sum_.setZero();
    for (std::size_t i = 0; i < count_; ++i)
      sum_ += samples_[i];
  }

  std::array<Vector, Capacity> samples_{};
  std::size_t window_ = Capacity;
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  Vector sum_ = Vector::Zero();
};

// The perception pipeline's corner filter: the paper averages 50 frames; the capacity allows a few seconds at
// 30 fps.
using CornerFilter = MovingAverage<8, 512>;

}  // namespace ildvs
