#include "swiftlet/control/betaflight_style_pid.h"

#include <cmath>

#include <gtest/gtest.h>

namespace swiftlet {
namespace {

BetaflightStyleSettings base() {
  BetaflightStyleSettings s;
  s.kp = 0.002f;
  s.ki = 0.02f;
  s.kd = 0.00004f;
  s.d_max = 0.0f;
  s.kff = 0.0f;
  s.iterm_limit = 1.0f;
  s.pidsum_limit = 10.0f;
  return s;
}

float run(BetaflightStylePid& pid, float sp, float gyro, int ticks, float throttle = 0.5f) {
  float u = 0.0f;
  for (int i = 0; i < ticks; ++i) u = pid.update({sp, gyro, throttle, true, false});
  return u;
}

TEST(BetaflightStyle, ProportionalOnRateError) {
  BetaflightStylePid pid;
  BetaflightStyleSettings s = base();
  s.ki = 0.0f;
  pid.configure(s);
  EXPECT_NEAR(pid.update({100.0f, 40.0f, 0.5f, true, false}), 0.002f * 60.0f, 1e-6f);
}

TEST(BetaflightStyle, SetpointStepGivesNoDerivativeKick) {
  BetaflightStylePid pid;
  pid.configure(base());
  run(pid, 0.0f, 0.0f, 10);
  pid.update({300.0f, 0.0f, 0.5f, true, false});
  EXPECT_FLOAT_EQ(pid.terms().d, 0.0f);
}

TEST(BetaflightStyle, DerivativeOpposesGyroAcceleration) {
  BetaflightStylePid pid;
  pid.configure(base());
  run(pid, 0.0f, 0.0f, 5);
  float gyro = 0.0f;
  for (int i = 0; i < 20; ++i) pid.update({0.0f, gyro += 5.0f, 0.5f, true, false});  // 2000 deg/s^2
  EXPECT_LT(pid.terms().d, 0.0f);
  EXPECT_NEAR(pid.terms().d, -0.00004f * 2000.0f, 0.00004f * 2000.0f * 0.05f);
}

TEST(BetaflightStyle, ItermRelaxHoldsIntegrationDuringFastSetpointMoves) {
  BetaflightStyleSettings s = base();
  s.kp = 0.0f;
  BetaflightStylePid relaxed, plain;
  relaxed.configure(s);
  s.iterm_relax_threshold = 0.0f;  // 1/threshold = 0: relax off
  plain.configure(s);
  run(relaxed, 0.0f, 0.0f, 2);
  run(plain, 0.0f, 0.0f, 2);
  // A 400 deg/s step: high-pass 400 >> 40 deg/s, so relaxed integration is ~0 at first.
  for (int i = 0; i < 8; ++i) {
    relaxed.update({400.0f, 0.0f, 0.5f, true, false});
    plain.update({400.0f, 0.0f, 0.5f, true, false});
  }
  EXPECT_LT(relaxed.terms().relax_factor, 0.05f);
  EXPECT_LT(relaxed.terms().i, 0.1f * plain.terms().i);
  // Once the set-point settles the high-pass decays and integration resumes.
  run(relaxed, 400.0f, 0.0f, 400);
  EXPECT_GT(relaxed.terms().relax_factor, 0.99f);
}

TEST(BetaflightStyle, DMaxBoostsDampingDuringFastMotionOnly) {
  BetaflightStyleSettings s = base();
  s.d_max = 0.00008f;
  s.dmax_gyro_ref = 2000.0f;
  BetaflightStylePid pid;
  pid.configure(s);
  run(pid, 0.0f, 0.0f, 50);
  EXPECT_FLOAT_EQ(pid.terms().d_boost, 0.0f);
  float gyro = 0.0f;
  for (int i = 0; i < 100; ++i)
    pid.update({0.0f, gyro += 10.0f, 0.5f, true, false});  // 4000 deg/s^2
  EXPECT_GT(pid.terms().d_boost, 0.9f);
  EXPECT_LT(pid.terms().d, -0.00004f * 4000.0f * 1.5f);  // more than base D
}

TEST(BetaflightStyle, FeedforwardFollowsSetpointDerivative) {
  BetaflightStyleSettings s = base();
  s.kp = s.ki = 0.0f;
  s.kff = 0.0001f;
  s.ff_cutoff_hz = 0.0f;  // unfiltered for an exact value
  BetaflightStylePid pid;
  pid.configure(s);
  pid.update({0.0f, 0.0f, 0.5f, true, false});
  pid.update({1.0f, 0.0f, 0.5f, true, false});  // 1 deg/s per tick = 400 deg/s^2
  EXPECT_NEAR(pid.terms().ff, 0.0001f * 400.0f, 1e-6f);
}

TEST(BetaflightStyle, LimitsItermAndSum) {
  BetaflightStyleSettings s = base();
  s.ki = 100.0f;
  s.iterm_limit = 0.2f;
  s.pidsum_limit = 0.3f;
  BetaflightStylePid pid;
  pid.configure(s);
  const float u = run(pid, 500.0f, 0.0f, 2000);
  EXPECT_FLOAT_EQ(pid.terms().i, 0.2f);
  EXPECT_FLOAT_EQ(u, 0.3f);
}

TEST(BetaflightStyle, InterpolatedDynamicLowPassIsWithinThreePercent) {
  // The dynamic PT1 interpolates alpha between its end points instead of dividing per sample.
  const float lo = pt1_alpha(75.0f, 400.0f), hi = pt1_alpha(150.0f, 400.0f);
  for (float t = 0.0f; t <= 1.0f; t += 0.05f) {
    const float exact = pt1_alpha(75.0f + 75.0f * t, 400.0f);
    EXPECT_NEAR(lo + (hi - lo) * t, exact, 0.03f * exact) << t;
  }
}

}  // namespace
}  // namespace swiftlet
