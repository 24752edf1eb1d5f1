// Also built alone under ThreadSanitizer (core_tsan_tests).
#include "swiftlet/exchange/triple_buffer.h"

#include <atomic>
#include <cstdint>
#include <thread>

#include <gtest/gtest.h>

namespace swiftlet {
namespace {

struct Snapshot {
  std::uint64_t sequence = 0;
  std::uint64_t payload[15] = {};  // every word derived from sequence: a torn copy shows
};

Snapshot make(std::uint64_t seq) {
  Snapshot s;
  s.sequence = seq;
  for (int i = 0; i < 15; ++i) s.payload[i] = seq * 2654435761u + static_cast<std::uint64_t>(i);
  return s;
}

bool consistent(const Snapshot& s) {
  for (int i = 0; i < 15; ++i) {
    if (s.payload[i] != s.sequence * 2654435761u + static_cast<std::uint64_t>(i)) return false;
  }
  return true;
}

TEST(TripleBuffer, EmptyUntilFirstWrite) {
  TripleBuffer<int> tb;
  int v = 42;
  EXPECT_FALSE(tb.read(v));
  EXPECT_FALSE(tb.has_value());
  EXPECT_EQ(v, 42);  // untouched
}

TEST(TripleBuffer, ReaderGetsNewestAndKeepsItUntilTheNext) {
  TripleBuffer<int> tb;
  tb.write(1);
  tb.write(2);
  tb.write(3);
  int v = 0;
  EXPECT_TRUE(tb.read(v));
  EXPECT_EQ(v, 3);  // older values are overwritten, not queued
  EXPECT_FALSE(tb.read(v));
  EXPECT_EQ(v, 3);  // no new value: the last one again
  tb.write(4);
  EXPECT_TRUE(tb.read(v));
  EXPECT_EQ(v, 4);
}

TEST(TripleBuffer, InterleavedWritesAndReadsNeverLoseTheNewest) {
  TripleBuffer<int> tb;
  int v = 0;
  for (int i = 1; i < 1000; ++i) {
    tb.write(i);
    if (i % 3 == 0) {
      ASSERT_TRUE(tb.read(v));
      ASSERT_EQ(v, i);
    }
  }
}

TEST(TripleBuffer, TwoThreadsHammeringSeeNoTornOrStaleValues) {
  TripleBuffer<Snapshot> tb;
  constexpr std::uint64_t kMinWrites = 200000;
  constexpr std::uint64_t kMinFreshReads = 2000;  // the two threads really did overlap
  std::atomic<std::uint64_t> fresh_reads{0};
  std::atomic<std::uint64_t> final_sequence{0};
  std::thread writer([&] {
    // Keep writing until both enough writes happened and the reader has taken enough fresh
    // values: on a loaded machine the scheduler may otherwise run the threads one after the
    // other, and the test would prove nothing about concurrency.
    std::uint64_t i = 1;
    for (; i <= kMinWrites || fresh_reads.load(std::memory_order_relaxed) < kMinFreshReads; ++i) {
      tb.write(make(i));
      if ((i & 63) == 0) std::this_thread::yield();  // lets a single-core run interleave too
    }
    final_sequence.store(i - 1, std::memory_order_release);
  });
  std::uint64_t last = 0, torn = 0, backwards = 0;
  Snapshot s;
  for (;;) {
    const std::uint64_t final_seq = final_sequence.load(std::memory_order_acquire);
    if (final_seq != 0 && last == final_seq) break;
    if (tb.read(s)) {
      fresh_reads.fetch_add(1, std::memory_order_relaxed);
      if (!consistent(s)) ++torn;
      if (s.sequence <= last) ++backwards;
      last = s.sequence;
    } else {
      std::this_thread::yield();
    }
  }
  writer.join();
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(backwards, 0u);                // each fresh read is strictly newer
  EXPECT_EQ(last, final_sequence.load());  // the final value always arrives
  EXPECT_GE(fresh_reads.load(), kMinFreshReads);
}

}  // namespace
}  // namespace swiftlet
