// DroneClock: the drone's clock mapped to the ground's from datagram timestamps, by the
// smallest delay of the window, across the 32-bit wrap, and following drift.
#include "swiftlet/ground/drone_clock.h"

#include <gtest/gtest.h>

namespace swiftlet::ground {
namespace {

TEST(DroneClockTest, TheFastestDatagramOfTheWindowSetsTheOffset) {
  DroneClock c;
  EXPECT_FALSE(c.valid());
  // ground = drone + 5 s; delays 3, 1 (the minimum), 7 ms.
  const std::uint64_t offset = 5'000'000;
  c.observe(1'000'000, 1'000'000 + offset + 3000);
  c.observe(1'020'000, 1'020'000 + offset + 1000);
  c.observe(1'040'000, 1'040'000 + offset + 7000);
  ASSERT_TRUE(c.valid());
  EXPECT_EQ(c.offset_us(), static_cast<std::int64_t>(offset + 1000));
  // A frame captured at drone 1 030 000: on the ground clock, late by the minimum delay only.
  EXPECT_EQ(c.to_ground_us(1'030'000), 1'030'000 + offset + 1000);
}

TEST(DroneClockTest, MapsAcrossTheWrapOfTheDroneClock) {
  DroneClock c;
  const std::uint32_t before_wrap = 0xFFFF'FF00u;  // 256 us before the 32-bit clock wraps
  c.observe(before_wrap, 10'000'000'000ull);
  c.observe(before_wrap + 1000u, 10'000'001'000ull);  // wrapped: 744
  EXPECT_EQ(c.to_ground_us(before_wrap + 500u), 10'000'000'500ull);
  EXPECT_EQ(c.to_ground_us(before_wrap - 500u), 9'999'999'500ull);  // before the wrap
}

TEST(DroneClockTest, OldMinimaLeaveTheWindowSoDriftIsFollowed) {
  DroneClock c;
  // The drone's crystal runs 100 ppm slow: the offset grows 100 us a second.
  std::uint64_t ground = 1'000'000'000;
  std::uint32_t drone = 0;
  for (int s = 0; s < 30; ++s) {
    for (int i = 0; i < 50; ++i) {
      ground += 20'000;
      drone += 19'998;
      c.observe(drone, ground + 500);  // a constant 0.5 ms delay
    }
  }
  // The smallest offset of the last 10 s is from ~9-10 s ago: within 1 ms of today's.
  const std::int64_t now_offset =
      static_cast<std::int64_t>(ground + 500) - static_cast<std::int64_t>(drone);
  EXPECT_LT(now_offset - c.offset_us(), 1100);
  EXPECT_GT(now_offset - c.offset_us(), 800);  // it does lag by the window (and says so in docs)
}

TEST(DroneClockTest, AReorderedDatagramDoesNotMoveTheNewest) {
  DroneClock c;
  c.observe(2'000'000, 7'000'000);
  c.observe(1'990'000, 7'000'500);  // sent earlier, arrived later
  EXPECT_EQ(c.to_ground_us(2'000'000), 7'000'000u);
}

}  // namespace
}  // namespace swiftlet::ground
