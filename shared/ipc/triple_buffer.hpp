// A wait-free latest-value buffer between exactly one writer thread and exactly one reader thread
// (docs/design.md §6).
//
// Three slots: the writer owns one (back), the reader owns one (front), and the third (middle) is handed over
// with a single atomic exchange. Neither side ever waits for the other, and a writer preempted in the middle
// of a write cannot stall the reader (which a seqlock would): the reader simply keeps its last value. Values
// are copied, never shared, so T only needs to be copy-assignable; storage is inline, nothing allocates after
// construction.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <new>
#include <type_traits>

namespace ildvs::ipc {

template <typename T>
class TripleBuffer {
  static_assert(std::is_copy_assignable_v<T>, "slots are copied");
  // Copies happen in the RT thread: T must copy without allocating or throwing (fixed-size values; Eigen's
  // fixed-size types qualify but do not declare it noexcept, so it cannot be asserted here).

 public:
  TripleBuffer() = default;
  explicit TripleBuffer(const T& initial) {
    for (auto& s : slots_)
      s.value = initial;
  }
  TripleBuffer(const TripleBuffer&) = delete;
  TripleBuffer& operator=(const TripleBuffer&) = delete;

  // --- writer side (one thread) ---

  // The slot the writer fills in place; call publish() when it is complete.
  T& back() noexcept { return slots_[back_].value; }
  // Hands the back slot to the reader; the previous middle slot (never read, or already superseded) becomes
  // the new back slot. Wait-free: one atomic exchange.
  void publish() noexcept {
    const std::uint8_t previous =
        middle_.exchange(static_cast<std::uint8_t>(back_ | fresh_bit), std::memory_order_acq_rel);
    back_ = static_cast<std::uint8_t>(previous & index_mask);
  }
  void write(const T& value) noexcept {
    back() = value;
    publish();
  }

  // --- reader side (one thread) ---

  // Takes the newest published value if there is one since the last call; true when front() changed.
  bool update() noexcept {
    if ((middle_.load(std::memory_order_relaxed) & fresh_bit) == 0) return false;
    const std::uint8_t previous = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = static_cast<std::uint8_t>(previous & index_mask);
    return true;
  }
  // The reader's current value: the initial one until the first update() that returned true.
  const T& front() const noexcept { return slots_[front_].value; }

 private:
  static constexpr std::uint8_t index_mask = 0x3;
  static constexpr std::uint8_t fresh_bit = 0x4;

  // One cache line per slot so the two sides never write to the same line.
  struct alignas(64) Slot {
    T value{};
  };

  std::array<Slot, 3> slots_{};
  alignas(64) std::atomic<std::uint8_t> middle_{1};
  alignas(64) std::uint8_t back_ = 0;   // writer-owned
  alignas(64) std::uint8_t front_ = 2;  // reader-owned
};

}  // namespace ildvs::ipc
