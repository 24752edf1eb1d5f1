#include "swiftlet/control/feedforward_brake.h"

#include <vector>

#include <gtest/gtest.h>

namespace swiftlet {
namespace {

constexpr float kRate = 400.0f;

// Feeds an error trajectory; returns u_b per tick (the change is e[k] - e[k-1]).
std::vector<float> run(FeedforwardBrake<float>& b, const std::vector<float>& errors) {
  std::vector<float> out;
  float previous = errors.front();
  for (float e : errors) {
    out.push_back(b.update(e, e - previous));
    previous = e;
  }
  return out;
}

std::vector<float> ramp(float from, float to, int steps) {
  std::vector<float> v;
  for (int i = 0; i <= steps; ++i)
    v.push_back(from + (to - from) * static_cast<float>(i) / static_cast<float>(steps));
  return v;
}

int pulses(const std::vector<float>& u) {
  int n = 0;
  for (float v : u) n += v != 0.0f ? 1 : 0;
  return n;
}

FeedforwardBrake<float> brake(float gain, std::uint16_t ticks = 1, float min_rate = 0.0f) {
  FeedforwardBrake<float> b;
  b.configure({gain, ticks, min_rate}, kRate);
  return b;
}

TEST(FeedforwardBrake, PulseIsMinusGainTimesClosingSpeedTimesSignOfError) {
  auto b = brake(0.1f);
  // e 10 -> 9.9 in one tick: de/dt = -40 deg/s; u_b = -0.1 * 40 * sign(+) = -4.
  EXPECT_FLOAT_EQ(b.update(9.9f, -0.1f), -4.0f);
  auto c = brake(0.1f);
  // Mirror case: e < 0, de/dt > 0 -> u_b = +4.
  EXPECT_FLOAT_EQ(c.update(-9.9f, 0.1f), 4.0f);
}

TEST(FeedforwardBrake, FiresExactlyOncePerConvergenceEvent) {
  auto b = brake(0.1f);
  const std::vector<float> u = run(b, ramp(10.0f, 0.5f, 100));
  EXPECT_EQ(pulses(u), 1);
  EXPECT_NE(u[1], 0.0f);  // on the first converging tick
  EXPECT_EQ(b.events(), 1u);
}

TEST(FeedforwardBrake, PulseLengthIsAParameter) {
  auto b = brake(0.1f, 3);
  const std::vector<float> u = run(b, ramp(10.0f, 0.5f, 100));
  EXPECT_EQ(pulses(u), 3);
  EXPECT_NE(u[1], 0.0f);
  EXPECT_NE(u[3], 0.0f);
  EXPECT_EQ(u[4], 0.0f);
}

TEST(FeedforwardBrake, ReArmsWhenTheErrorGrowsAgain) {
  auto b = brake(0.1f);
  std::vector<float> e = ramp(10.0f, 5.0f, 20);         // converge: fires
  for (float v : ramp(5.0f, 8.0f, 10)) e.push_back(v);  // grows: re-arm
  for (float v : ramp(8.0f, 1.0f, 20)) e.push_back(v);  // converges again: fires again
  EXPECT_EQ(pulses(run(b, e)), 2);
}

TEST(FeedforwardBrake, ReArmsWhenTheErrorChangesSign) {
  auto b = brake(0.1f);
  // Overshoot: 5 -> -5 in a straight line. Fires at the start (e > 0 closing); after the zero
  // crossing e < 0 and de/dt < 0 is growing, no pulse; then closing back from -5 fires again.
  std::vector<float> e = ramp(5.0f, -5.0f, 40);
  for (float v : ramp(-5.0f, 0.0f, 20)) e.push_back(v);
  const std::vector<float> u = run(b, e);
  EXPECT_EQ(pulses(u), 2);
  EXPECT_LT(u[1], 0.0f);   // first pulse opposes a positive error
  EXPECT_GT(u[42], 0.0f);  // second opposes the negative error, on its first closing tick
}

TEST(FeedforwardBrake, HoldingStillDoesNotReArm) {
  auto b = brake(0.1f);
  std::vector<float> e = ramp(10.0f, 5.0f, 10);
  for (int i = 0; i < 20; ++i) e.push_back(5.0f);       // stalls: no growth, no sign change
  for (float v : ramp(5.0f, 1.0f, 10)) e.push_back(v);  // closing again is the same event
  EXPECT_EQ(pulses(run(b, e)), 1);
}

TEST(FeedforwardBrake, PulseIsCutShortWhenConvergenceEnds) {
  auto b = brake(0.1f, 10);
  std::vector<float> e = ramp(10.0f, 9.0f, 3);     // 3 converging ticks
  for (int i = 0; i < 20; ++i) e.push_back(9.0f);  // then still
  EXPECT_EQ(pulses(run(b, e)), 3);
}

TEST(FeedforwardBrake, MinRateIgnoresNoise) {
  auto b = brake(0.1f, 1, 8.0f);  // 8 deg/s = 0.02 deg per tick
  std::vector<float> e;
  for (int i = 0; i < 100; ++i) e.push_back(5.0f + (i % 2 == 0 ? 0.005f : -0.005f));
  EXPECT_EQ(pulses(run(b, e)), 0);
  EXPECT_EQ(pulses(run(b, ramp(5.0f, 1.0f, 10))), 1);  // 0.4 deg/tick = 160 deg/s: real closing
}

TEST(FeedforwardBrake, ZeroGainIsOff) {
  auto b = brake(0.0f);
  EXPECT_EQ(pulses(run(b, ramp(10.0f, 0.0f, 50))), 0);
}

TEST(FeedforwardBrake, FixedPointFiresTheSamePulses) {
  FeedforwardBrake<Q16> b;
  b.configure({0.1f, 1, 0.0f}, kRate);
  int n = 0;
  float previous = 10.0f;
  for (float e : ramp(10.0f, 0.5f, 100)) {
    const Q16 u = b.update(Q16(e), Q16(e) - Q16(previous));
    if (!(u == Q16(0.0f))) {
      ++n;
      EXPECT_NEAR(u.to_float(), -0.1f * 400.0f * 0.095f, 2e-3f);
    }
    previous = e;
  }
  EXPECT_EQ(n, 1);
}

}  // namespace
}  // namespace swiftlet
