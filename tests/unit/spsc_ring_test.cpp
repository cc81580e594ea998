#include "ipc/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <thread>

namespace ildvs::ipc {
namespace {

TEST(SpscRing, FifoOrderAndEmptyPop) {
  SpscRing<int, 4> ring;
  int out = -1;
  EXPECT_FALSE(ring.try_pop(out));
  EXPECT_TRUE(ring.try_push(1));
  EXPECT_TRUE(ring.try_push(2));
  EXPECT_EQ(ring.size_approx(), 2u);
  ASSERT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out, 1);
  ASSERT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out, 2);
  EXPECT_FALSE(ring.try_pop(out));
}

TEST(SpscRing, FullRingRefusesAndCountsDrops) {
  SpscRing<int, 4> ring;
  for (int i = 0; i < 4; ++i)
    EXPECT_TRUE(ring.try_push(i));
  EXPECT_FALSE(ring.try_push(99));
  EXPECT_FALSE(ring.try_push(100));
  EXPECT_EQ(ring.dropped(), 2u);
  int out = -1;
  ASSERT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out, 0);  // the oldest is kept; the refused ones are gone
  EXPECT_TRUE(ring.try_push(4));
  for (int expected = 1; expected <= 4; ++expected) {
    ASSERT_TRUE(ring.try_pop(out));
    EXPECT_EQ(out, expected);
  }
}

TEST(SpscRing, WrapsAroundManyTimes) {
  SpscRing<std::uint64_t, 8> ring;
  std::uint64_t next_out = 0;
  for (std::uint64_t i = 0; i < 1000; ++i) {
    ASSERT_TRUE(ring.try_push(i));
    if (i % 3 == 2) {
      std::uint64_t v = 0;
      while (ring.try_pop(v))
        EXPECT_EQ(v, next_out++);
    }
  }
  std::uint64_t v = 0;
  while (ring.try_pop(v))
    EXPECT_EQ(v, next_out++);
  EXPECT_EQ(next_out, 1000u);
}

struct Record {
  std::array<std::uint64_t, 16> words{};
};

// Producer and consumer on two threads: every element arrives whole, in order, exactly once, or is counted as
// dropped. Run under ThreadSanitizer in the tsan build.
TEST(SpscRingStress, EveryElementArrivesOnceInOrderOrIsCountedDropped) {
  constexpr std::uint64_t pushes = 300000;
  SpscRing<Record, 64> ring;
  std::atomic<bool> done{false};
  std::uint64_t accepted = 0;
  std::thread producer([&] {
    for (std::uint64_t seq = 1; seq <= pushes; ++seq) {
      Record r;
      r.words.fill(seq);
      accepted += ring.try_push(r) ? 1 : 0;
    }
    done.store(true, std::memory_order_release);
  });
  std::uint64_t received = 0;
  std::uint64_t last = 0;
  std::uint64_t torn = 0;
  std::uint64_t out_of_order = 0;
  Record r;
  for (;;) {
    if (ring.try_pop(r)) {
      ++received;
      for (const auto w : r.words)
        torn += (w != r.words[0]) ? 1 : 0;
      out_of_order += (r.words[0] <= last) ? 1 : 0;
      last = r.words[0];
    } else if (done.load(std::memory_order_acquire) && ring.size_approx() == 0) {
      break;
    }
  }
  producer.join();
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(out_of_order, 0u);
  EXPECT_EQ(received, accepted);
  EXPECT_EQ(received + ring.dropped(), pushes);
}

}  // namespace
}  // namespace ildvs::ipc
