#include "swiftlet/timing/loop_stats.h"

#include <gtest/gtest.h>

#include "swiftlet/timing/us_histogram.h"
#include "swiftlet/timing/wake_supervisor.h"

namespace swiftlet {
namespace {

LoopStats stats_400hz() {
  LoopStats s;
  s.configure(400.0f, 400);
  return s;
}

TEST(LoopStats, PerfectPeriodsGiveNominalRateAndZeroJitter) {
  LoopStats s = stats_400hz();
  std::uint64_t t = 5000;
  for (int i = 0; i <= 400; ++i, t += 2500) s.on_tick(t);
  const LoopTiming& lt = s.timing();
  EXPECT_EQ(lt.windows, 1u);
  EXPECT_NEAR(lt.rate_hz, 400.0f, 0.01f);
  EXPECT_EQ(lt.jitter_max_us, 0u);
  EXPECT_EQ(lt.jitter_p99_us, 0u);
  EXPECT_TRUE(s.rate_ok(0.95f));
}

TEST(LoopStats, NoFiguresBeforeTheFirstWindow) {
  LoopStats s = stats_400hz();
  std::uint64_t t = 0;
  for (int i = 0; i < 100; ++i, t += 2500) s.on_tick(t);
  EXPECT_EQ(s.timing().windows, 0u);
  EXPECT_FALSE(s.rate_ok(0.5f));  // arming waits for a measured rate
}

TEST(LoopStats, PercentilesFromAKnownDistribution) {
  LoopStats s = stats_400hz();
  std::uint64_t t = 0;
  s.on_tick(t);
  // 400 periods: 390 exact, 6 late by 10 us, 4 late by 200 us. Sorted, ranks 391-396 are the
  // 10 us periods and 397-400 the 200 us ones.
  for (int i = 0; i < 400; ++i) {
    const std::uint64_t period = i < 390 ? 2500 : (i < 396 ? 2510 : 2700);
    t += period;
    s.on_tick(t);
  }
  const LoopTiming& lt = s.timing();
  EXPECT_EQ(lt.jitter_min_us, 0u);
  EXPECT_EQ(lt.jitter_p50_us, 0u);
  EXPECT_EQ(lt.jitter_p99_us, 10u);  // nearest rank ceil(0.99 * 400) = 396
  EXPECT_EQ(lt.jitter_max_us, 200u);
}

TEST(LoopStats, P99SeparatesRareFromCommonJitter) {
  LoopStats s = stats_400hz();
  std::uint64_t t = 0;
  s.on_tick(t);
  for (int i = 0; i < 400; ++i) {
    t += i % 2 == 0 ? 2503u : 2497u;  // +-3 us everywhere
    if (i == 100) t += 900;           // one late tick
    s.on_tick(t);
  }
  EXPECT_EQ(s.timing().jitter_p50_us, 3u);
  EXPECT_EQ(s.timing().jitter_p99_us, 3u);
  EXPECT_GE(s.timing().jitter_max_us, 900u);
}

TEST(LoopStats, HugeJitterLandsInOverflowAndMaxIsExact) {
  LoopStats s = stats_400hz();
  std::uint64_t t = 0;
  s.on_tick(t);
  for (int i = 0; i < 400; ++i) {
    t += i == 0 ? 2500 + 5000 : 2500;
    s.on_tick(t);
  }
  EXPECT_EQ(s.timing().jitter_max_us, 5000u);
}

TEST(LoopStats, CountsOverruns) {
  LoopStats s = stats_400hz();
  std::uint64_t t = 0;
  s.on_tick(t);
  s.on_tick(t += 2500);
  s.on_tick(t += 4000);  // > 1.5 periods: a missed deadline
  s.on_execution(1000);
  s.on_execution(2600);  // work longer than the period
  EXPECT_EQ(s.timing().overruns, 2u);
}

TEST(LoopStats, SlowLoopFailsRateCheck) {
  LoopStats s = stats_400hz();
  std::uint64_t t = 0;
  for (int i = 0; i <= 400; ++i, t += 2800) s.on_tick(t);  // 357 Hz
  EXPECT_NEAR(s.timing().rate_hz, 357.14f, 0.1f);
  EXPECT_FALSE(s.rate_ok(0.95f));
  EXPECT_TRUE(s.rate_ok(0.85f));
}

TEST(LoopStats, BackwardsClockIsBounded) {
  LoopStats s = stats_400hz();
  s.on_tick(10000);
  s.on_tick(5000);  // clock stepped back: period 0, jitter one period
  for (int i = 1; i < 400; ++i) s.on_tick(5000 + static_cast<std::uint64_t>(i) * 2500);
  EXPECT_EQ(s.timing().jitter_max_us, 2500u);
}

// Sample age: one value per tick, percentiles per window; unknown until a sample had a time.
TEST(LoopStats, SampleAgeOverTheWindow) {
  LoopStats s = stats_400hz();
  std::uint64_t t = 0;
  s.on_tick(t);
  for (int i = 0; i < 400; ++i) {
    t += 2500;
    s.on_tick(t);
    if (i == 200) {
      EXPECT_FALSE(s.timing().sample_age_known);
    }
    if (i < 399) s.on_sample_age(static_cast<std::uint32_t>((i % 100) * 25));  // 0 .. 2475 us
  }
  const LoopTiming& lt = s.timing();
  ASSERT_EQ(lt.windows, 1u);
  EXPECT_TRUE(lt.sample_age_known);
  EXPECT_NEAR(static_cast<double>(lt.sample_age_p50_us), 1250.0, 30.0);
  EXPECT_NEAR(static_cast<double>(lt.sample_age_p99_us), 2475.0, 30.0);
  // A window without timed samples says so.
  for (int i = 0; i < 400; ++i) s.on_tick(t += 2500);
  EXPECT_FALSE(s.timing().sample_age_known);
}

TEST(UsHistogram, BinsPercentilesAndOverflow) {
  UsHistogram<8, 4> h;              // 0-3, 4-7, ..., 24-27, overflow from 28
  EXPECT_EQ(h.percentile(50), 0u);  // empty
  for (std::uint32_t v : {1u, 2u, 5u, 9u, 13u, 100u}) h.add(v);
  EXPECT_EQ(h.count(), 6u);
  EXPECT_EQ(h.min(), 1u);
  EXPECT_EQ(h.max(), 100u);
  EXPECT_EQ(h.percentile(50), 7u);     // rank 3 (5) falls in bin 4-7: its upper edge
  EXPECT_EQ(h.percentile(100), 100u);  // the overflow bin: the exact maximum
  h.clear();
  EXPECT_EQ(h.count(), 0u);
}

TEST(WakeSupervisor, FallsBackToTheTimerOnceAfterThreeMissedDataReadies) {
  WakeSupervisor w;
  w.start(WakeSource::kDataReady, 400.0f);
  EXPECT_EQ(w.timeout_us(), 5000u);  // two periods
  EXPECT_FALSE(w.on_wait(false));
  EXPECT_FALSE(w.on_wait(false));
  EXPECT_FALSE(w.on_wait(true));  // an edge came: the count starts again
  EXPECT_FALSE(w.on_wait(false));
  EXPECT_FALSE(w.on_wait(false));
  EXPECT_TRUE(w.on_wait(false));  // the third in a row
  EXPECT_EQ(w.source(), WakeSource::kTimer);
  EXPECT_TRUE(w.fell_back());
  EXPECT_EQ(w.timeout_us(), WakeSupervisor::kTimerTimeoutUs);
  EXPECT_FALSE(w.on_wait(false));  // on the timer a miss is the watchdog's business
  EXPECT_EQ(w.misses(), 6u);
  WakeSupervisor timer;
  timer.start(WakeSource::kTimer, 400.0f);
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(timer.on_wait(false));
}

TEST(WakeSupervisor, WidensA32BitStamp) {
  const std::uint64_t now = (std::uint64_t{5} << 32) + 100;  // just past a 32-bit wrap
  EXPECT_EQ(widen_us(now, 0xFFFFFF00u), now - 100 - 256);
  EXPECT_EQ(widen_us(now, 40u), now - 60);
  EXPECT_EQ(widen_us(now, 100u), now);
}

}  // namespace
}  // namespace swiftlet
