#include "swiftlet/timing/rate_scheduler.h"

#include <gtest/gtest.h>

namespace swiftlet {
namespace {

int count_due(RateScheduler& s, int task, int ticks) {
  int n = 0;
  for (int i = 0; i < ticks; ++i) {
    n += s.due(task) ? 1 : 0;
    s.advance();
  }
  return n;
}

TEST(RateScheduler, DividesTheBaseRate) {
  RateScheduler s;
  s.configure(400.0f);
  const int telemetry = s.add_task(50.0f);
  const int slow = s.add_task(10.0f);
  EXPECT_FLOAT_EQ(s.task_rate_hz(telemetry), 50.0f);
  EXPECT_EQ(count_due(s, telemetry, 400), 50);
  s.configure(400.0f);
  EXPECT_EQ(s.add_task(10.0f), 0);
  EXPECT_EQ(count_due(s, 0, 400), 10);
  (void)slow;
}

TEST(RateScheduler, RatesAboveBaseRunEveryTickAndRatesRound) {
  RateScheduler s;
  s.configure(400.0f);
  const int fast = s.add_task(1000.0f);
  const int odd = s.add_task(60.0f);  // 400/60 = 6.67 -> every 7th tick, 57.1 Hz
  EXPECT_FLOAT_EQ(s.task_rate_hz(fast), 400.0f);
  EXPECT_NEAR(s.task_rate_hz(odd), 57.14f, 0.01f);
}

TEST(RateScheduler, RejectsBadTasks) {
  RateScheduler s;
  s.configure(400.0f);
  EXPECT_EQ(s.add_task(0.0f), -1);
  for (int i = 0; i < RateScheduler::kMaxTasks; ++i) EXPECT_GE(s.add_task(10.0f), 0);
  EXPECT_EQ(s.add_task(10.0f), -1);
  EXPECT_FALSE(s.due(-1));
  EXPECT_FALSE(s.due(99));
}

TEST(RateScheduler, RateCanChange) {
  RateScheduler s;
  s.configure(400.0f);
  const int t = s.add_task(50.0f);
  s.set_rate(t, 200.0f);
  EXPECT_EQ(count_due(s, t, 400), 200);
}

}  // namespace
}  // namespace swiftlet
