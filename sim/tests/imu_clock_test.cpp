// The simulated IMU clock and the control loop's wake-up (SimConfig::imu_clock), in lockstep:
// how old the sample is when the step uses it, on the timer and on data-ready, and the fall-back
// when data-ready stops.
#include <cmath>

#include <gtest/gtest.h>

#include "swiftlet/math/angle.h"
#include "swiftlet/math/euler.h"
#include "swiftlet/sim/jitter_histogram.h"
#include "swiftlet/sim/scripted_pilot.h"
#include "swiftlet/sim/simulation.h"

namespace swiftlet::sim {
namespace {

Vehicle micro() { return load_vehicle(preset_path("micro_s3_cam")); }

SimConfig with_timing(ImuTiming t) {
  SimConfig c;
  c.imu_clock.timing = t;
  return c;
}

TEST(ImuClock, AtTheTickTheSampleHasNoAgeAndNoMeasuredTime) {
  Simulation s(micro(), SimConfig{});
  s.run(2.0);
  EXPECT_EQ(s.last_sample_age_us(), 0u);
  EXPECT_FALSE(s.controller().telemetry().loop.sample_age_known);
  EXPECT_EQ(s.wake_source(), WakeSource::kTimer);
}

// On the timer the IMU's own clock (0.2 % slow) slides under the ticks: the age sweeps the
// whole sample period, p50 about half of it.
TEST(ImuClock, OnTheTimerTheSampleAgeBeatsOverAPeriod) {
  Simulation s(micro(), with_timing(ImuTiming::kTimer));
  JitterHistogram age;
  s.run(10.0, [&](const Simulation& sim) { age.add(sim.last_sample_age_us()); });
  EXPECT_NEAR(static_cast<double>(age.percentile(0.5)), 1250.0, 150.0);
  EXPECT_GT(age.percentile(0.99), 2400u);
  EXPECT_LT(age.max(), 2510u);  // never more than one IMU period (2505 us)
  const LoopTiming& loop = s.controller().telemetry().loop;
  EXPECT_TRUE(loop.sample_age_known);  // the flight core's own statistics see the same
  EXPECT_EQ(loop.wake, WakeSource::kTimer);
  EXPECT_NEAR(loop.rate_hz, 400.0f, 0.5f);
}

TEST(ImuClock, OnDataReadyTheAgeIsTheWakeLatency) {
  Simulation s(micro(), with_timing(ImuTiming::kDataReady));
  JitterHistogram age;
  s.run(10.0, [&](const Simulation& sim) { age.add(sim.last_sample_age_us()); });
  EXPECT_EQ(age.percentile(0.5), 15u);
  EXPECT_EQ(age.max(), 15u);
  const LoopTiming& loop = s.controller().telemetry().loop;
  EXPECT_EQ(loop.wake, WakeSource::kDataReady);
  EXPECT_TRUE(loop.sample_age_known);
  EXPECT_LE(loop.sample_age_p99_us, 19u);   // 4 us bins
  EXPECT_NEAR(loop.rate_hz, 399.2f, 0.2f);  // the loop runs at the IMU's rate: 400 Hz - 0.2 %
}

// Data-ready stops in a hover: after three missed waits the loop is on the timer, the
// statistics say so, and the drone keeps flying level.
TEST(ImuClock, WhenDataReadyStopsTheLoopFallsBackToTheTimerAndKeepsFlying) {
  SimConfig c = with_timing(ImuTiming::kDataReady);
  c.imu_clock.data_ready_lost_s = 8.0;
  Simulation s(micro(), c);
  ScriptedPilot pilot(s);
  pilot.arm();
  pilot.fly(6.0);  // 7.25 s with the arming
  ASSERT_EQ(s.controller().state(), FlightState::kArmed)
      << to_string(s.controller().telemetry().arm_refusal);
  EXPECT_EQ(s.wake_source(), WakeSource::kDataReady);
  float worst = 0.0f;
  pilot.fly(10.0, [&] {
    const EulerZyx e = euler_from_quaternion(s.model().state().attitude);
    worst = std::max({worst, std::fabs(rad_to_deg(e.roll)), std::fabs(rad_to_deg(e.pitch))});
  });
  EXPECT_EQ(s.wake_source(), WakeSource::kTimer);
  EXPECT_EQ(s.controller().telemetry().loop.wake, WakeSource::kTimer);
  EXPECT_FALSE(s.controller().telemetry().loop.sample_age_known);  // no data-ready: no sample time
  EXPECT_EQ(s.controller().state(), FlightState::kArmed);
  EXPECT_LT(worst, 3.0f);
}

}  // namespace
}  // namespace swiftlet::sim
