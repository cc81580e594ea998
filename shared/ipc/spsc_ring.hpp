// A bounded single-producer single-consumer ring (docs/design.md §6): the RT thread pushes, a non-RT thread
// pops. Both sides are wait-free; a full ring refuses the push and counts it rather than blocking the
// producer. Storage is inline: construct it once at start-up (it can be large), nothing allocates afterwards.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace ildvs::ipc {

template <typename T, std::size_t Capacity>
class SpscRing {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "capacity must be a power of two");
  static_assert(std::is_copy_assignable_v<T>, "elements are copied");
  // Copies happen in the RT thread: T must copy without allocating or throwing (fixed-size values; Eigen's
  // fixed-size types qualify but do not declare it noexcept, so it cannot be asserted here).

 public:
  static constexpr std::size_t capacity = Capacity;

  SpscRing() = default;
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  // Producer: false (and dropped() + 1) when the ring is full.
  bool try_push(const T& value) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail - head_cache_ == Capacity) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (tail - head_cache_ == Capacity) {
        dropped_.fetch_add(1, std::memory_order_relaxed);
        return false;
      }
    }
    slots_[tail & mask] = value;
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Consumer: false when the ring is empty.
  bool try_pop(T& out) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head == tail_cache_) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (head == tail_cache_) return false;
    }
    out = slots_[head & mask];
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Pushes refused because the ring was full (any thread may read it).
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
  // Elements waiting; exact only when both sides are quiet.
  std::size_t size_approx() const noexcept {
    return tail_.load(std::memory_order_acquire) - head_.load(std::memory_order_acquire);
  }

 private:
  static constexpr std::size_t mask = Capacity - 1;

  // Indices grow without wrapping (size_t overflow would take centuries at 1 kHz); slot = index & mask.
  alignas(64) std::atomic<std::size_t> head_{0};  // next slot to pop, written by the consumer
  std::size_t tail_cache_ = 0;                    // consumer's copy of tail_
  alignas(64) std::atomic<std::size_t> tail_{0};  // next slot to push, written by the producer
  std::size_t head_cache_ = 0;                    // producer's copy of head_
  alignas(64) std::atomic<std::uint64_t> dropped_{0};
  alignas(64) std::array<T, Capacity> slots_{};
};

}  // namespace ildvs::ipc
