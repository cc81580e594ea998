#include "ipc/triple_buffer.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <thread>

namespace ildvs::ipc {
namespace {

TEST(TripleBuffer, ReaderSeesInitialValueUntilFirstPublish) {
  TripleBuffer<int> buffer(7);
  EXPECT_FALSE(buffer.update());
  EXPECT_EQ(buffer.front(), 7);
  buffer.write(8);
  EXPECT_EQ(buffer.front(), 7);  // not taken yet
  EXPECT_TRUE(buffer.update());
  EXPECT_EQ(buffer.front(), 8);
  EXPECT_FALSE(buffer.update());  // nothing new: no change
  EXPECT_EQ(buffer.front(), 8);
}

TEST(TripleBuffer, ReaderGetsOnlyTheNewestOfSeveralWrites) {
  TripleBuffer<int> buffer(0);
  for (int i = 1; i <= 5; ++i)
    buffer.write(i);
  EXPECT_TRUE(buffer.update());
  EXPECT_EQ(buffer.front(), 5);
  EXPECT_FALSE(buffer.update());
}

TEST(TripleBuffer, WriterNeverOverwritesTheSlotTheReaderHolds) {
  TripleBuffer<int> buffer(0);
  buffer.write(1);
  ASSERT_TRUE(buffer.update());
  const int* held = &buffer.front();
  // Many writes without the reader taking any: the reader's slot must stay untouched.
  for (int i = 2; i < 100; ++i) {
    buffer.back() = i;
    EXPECT_NE(&buffer.back(), held);
    buffer.publish();
  }
  EXPECT_EQ(*held, 1);
  EXPECT_TRUE(buffer.update());
  EXPECT_EQ(buffer.front(), 99);
}

// A payload large enough that a torn copy would be visible: every word carries the same sequence number.
struct Payload {
  std::array<std::uint64_t, 32> words{};
};

// Two threads hammer the buffer; the reader must only ever see whole values with non-decreasing sequence
// numbers. Run under ThreadSanitizer in the tsan build (tools/build build-tsan -DILDVS_SANITIZE=thread).
TEST(TripleBufferStress, ReaderSeesWholeMonotonicValues) {
  constexpr std::uint64_t writes = 200000;
  TripleBuffer<Payload> buffer;
  std::thread writer([&] {
    for (std::uint64_t seq = 1; seq <= writes; ++seq) {
      Payload& p = buffer.back();
      p.words.fill(seq);
      buffer.publish();
    }
  });
  std::uint64_t last = 0;
  std::uint64_t torn = 0;
  std::uint64_t backwards = 0;
  std::uint64_t taken = 0;
  while (last < writes) {
    if (!buffer.update()) continue;
    ++taken;
    const Payload& p = buffer.front();
    const std::uint64_t seq = p.words[0];
    for (const auto w : p.words)
      torn += (w != seq) ? 1 : 0;
    backwards += (seq < last) ? 1 : 0;
    last = seq;
  }
  writer.join();
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(backwards, 0u);
  EXPECT_EQ(last, writes);  // the final value always arrives
  EXPECT_GT(taken, 0u);
}

}  // namespace
}  // namespace ildvs::ipc
