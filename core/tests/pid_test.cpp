#include "swiftlet/control/pid.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace swiftlet {
namespace {

constexpr float kRate = 400.0f;
constexpr float kDt = 1.0f / kRate;

PidSettings gains(float kp, float ki, float kd) {
  PidSettings s;
  s.kp = kp;
  s.ki = ki;
  s.kd = kd;
  s.integral_limit = 100.0f;
  s.output_limit = 1000.0f;
  s.sample_rate_hz = kRate;
  return s;
}

PidInput<float> at(float setpoint, float measurement) {
  PidInput<float> in;
  in.setpoint = setpoint;
  in.measurement = measurement;
  return in;
}

PidInput<float> with_rate(float setpoint, float measurement, float rate) {
  PidInput<float> in = at(setpoint, measurement);
  in.measurement_rate = rate;
  in.has_measurement_rate = true;
  return in;
}

TEST(Pid, ProportionalTerm) {
  Pid<float> pid;
  pid.configure(gains(2.0f, 0.0f, 0.0f));
  EXPECT_FLOAT_EQ(pid.update(at(5.0f, 2.0f)), 6.0f);  // 2 * (5 - 2)
}

TEST(Pid, IntegralAccumulatesKiTimesErrorTimesDt) {
  Pid<float> pid;
  pid.configure(gains(0.0f, 4.0f, 0.0f));
  float u = 0.0f;
  for (int i = 0; i < 10; ++i) u = pid.update(at(1.0f, 0.0f));
  EXPECT_NEAR(u, 10 * 4.0f * 1.0f * kDt, 1e-6f);  // 0.1
}

TEST(Pid, DerivativeUsesMeasuredRateWhenGiven) {
  Pid<float> pid;
  pid.configure(gains(0.0f, 0.0f, 0.5f));
  // de/dt = -rate = -10 deg/s: D = 0.5 * -10 = -5.
  EXPECT_NEAR(pid.update(with_rate(0.0f, 0.0f, 10.0f)), -5.0f, 1e-5f);
}

TEST(Pid, DerivativeOnMeasurementByDifferencing) {
  Pid<float> pid;
  pid.configure(gains(0.0f, 0.0f, 0.5f));
  pid.update(at(0.0f, 0.0f));
  // y rises 0.1 per tick = 40 units/s: D = -0.5 * 40 = -20.
  EXPECT_NEAR(pid.update(at(0.0f, 0.1f)), -20.0f, 1e-4f);
}

TEST(Pid, SetpointStepGivesNoDerivativeKick) {
  Pid<float> pid;
  pid.configure(gains(0.0f, 0.0f, 0.5f));
  pid.update(at(0.0f, 1.0f));
  EXPECT_FLOAT_EQ(pid.update(at(50.0f, 1.0f)), 0.0f);  // set-point jumps, measurement still
}

TEST(Pid, DerivativeLowPassIsFirstOrder) {
  PidSettings s = gains(0.0f, 0.0f, 1.0f);
  s.d_cutoff_hz = 20.0f;
  Pid<float> pid;
  pid.configure(s);
  const float alpha = pt1_alpha(20.0f, kRate);
  // Constant measured rate -1: unfiltered D = +1; filtered D after n ticks = 1 - (1-alpha)^n.
  float u = 0.0f;
  for (int n = 1; n <= 5; ++n) {
    u = pid.update(with_rate(0.0f, 0.0f, -1.0f));
    EXPECT_NEAR(u, 1.0f - std::pow(1.0f - alpha, static_cast<float>(n)), 1e-5f);
  }
}

TEST(Pid, IntegralIsClampedToItsLimit) {
  PidSettings s = gains(0.0f, 100.0f, 0.0f);
  s.integral_limit = 2.0f;
  Pid<float> pid;
  pid.configure(s);
  for (int i = 0; i < 1000; ++i) pid.update(at(10.0f, 0.0f));
  EXPECT_FLOAT_EQ(pid.integral(), 2.0f);
  for (int i = 0; i < 1000; ++i) pid.update(at(-10.0f, 0.0f));
  EXPECT_FLOAT_EQ(pid.integral(), -2.0f);
}

TEST(Pid, ConditionalIntegrationStopsWindupIntoTheOutputLimit) {
  PidSettings s = gains(1.0f, 10.0f, 0.0f);
  s.output_limit = 5.0f;
  Pid<float> pid;
  pid.configure(s);
  // Error 10: P alone (10) exceeds the limit, so the output is clipped from the first tick.
  pid.update(at(10.0f, 0.0f));
  const float after_first = pid.integral();
  for (int i = 0; i < 100; ++i) EXPECT_FLOAT_EQ(pid.update(at(10.0f, 0.0f)), 5.0f);
  EXPECT_FLOAT_EQ(pid.integral(), after_first);  // frozen while pushing into the clip
  // Error reverses: integration that unwinds is allowed at once.
  pid.update(at(-1.0f, 0.0f));
  EXPECT_LT(pid.integral(), after_first);
}

TEST(Pid, DownstreamSaturationFreezesGrowthButAllowsUnwinding) {
  Pid<float> pid;
  pid.configure(gains(0.0f, 10.0f, 0.0f));
  for (int i = 0; i < 10; ++i) pid.update(at(1.0f, 0.0f));
  const float before = pid.integral();
  PidInput<float> in = at(1.0f, 0.0f);
  in.downstream_saturated = true;
  pid.update(in);
  EXPECT_FLOAT_EQ(pid.integral(), before);
  in.setpoint = -1.0f;
  pid.update(in);
  EXPECT_LT(pid.integral(), before);
}

TEST(Pid, IntegrationCanBeHeld) {
  Pid<float> pid;
  pid.configure(gains(0.0f, 10.0f, 0.0f));
  PidInput<float> in = at(1.0f, 0.0f);
  in.allow_integration = false;
  for (int i = 0; i < 10; ++i) pid.update(in);
  EXPECT_FLOAT_EQ(pid.integral(), 0.0f);
}

TEST(Pid, OutputIsClamped) {
  PidSettings s = gains(100.0f, 0.0f, 0.0f);
  s.output_limit = 3.0f;
  Pid<float> pid;
  pid.configure(s);
  EXPECT_FLOAT_EQ(pid.update(at(1.0f, 0.0f)), 3.0f);
  EXPECT_FLOAT_EQ(pid.update(at(-1.0f, 0.0f)), -3.0f);
}

TEST(Pid, ReconfigureKeepsIntegralAndResetClearsIt) {
  Pid<float> pid;
  pid.configure(gains(0.0f, 10.0f, 0.0f));
  for (int i = 0; i < 10; ++i) pid.update(at(1.0f, 0.0f));
  const float i_before = pid.integral();
  pid.configure(gains(1.0f, 5.0f, 0.1f));  // in-flight retune: no bump
  EXPECT_FLOAT_EQ(pid.integral(), i_before);
  pid.reset();
  EXPECT_FLOAT_EQ(pid.integral(), 0.0f);
}

// The textbook discrete PID with D on the measured rate, written out independently.
struct TextbookPid {
  float kp, ki, kd, integral = 0.0f;
  float update(float sp, float y, float rate) {
    const float e = sp - y;
    integral += ki * e * kDt;
    return kp * e + integral + kd * -rate;
  }
};

std::vector<PidInput<float>> trajectory() {
  std::vector<PidInput<float>> v;
  float y = 0.0f;
  for (int i = 0; i < 800; ++i) {
    const float t = static_cast<float>(i) * kDt;
    const float sp = t < 1.0f ? 25.0f : -15.0f;
    const float rate = 60.0f * std::sin(7.0f * t);
    y += rate * kDt;
    v.push_back(with_rate(sp, y, rate));
  }
  return v;
}

TEST(Pid, ClassicalConfigurationIsTheTextbookPid) {
  Pid<float> pid;
  pid.configure(gains(3.0f, 1.5f, 0.2f));  // S disabled, k_b = 0
  TextbookPid ref{3.0f, 1.5f, 0.2f};
  for (const PidInput<float>& in : trajectory()) {
    EXPECT_NEAR(pid.update(in), ref.update(in.setpoint, in.measurement, in.measurement_rate),
                1e-3f);
  }
}

TEST(Pid, HybridWithoutBrakingScalesOnlyTheDerivativeByS) {
  PidSettings classical = gains(3.0f, 1.5f, 0.2f);
  PidSettings hybrid = classical;
  hybrid.selective = {true, 3.0f, 0.2f, 10.0f, 5.0f};
  Pid<float> c, h;
  c.configure(classical);
  h.configure(hybrid);
  int scaled_ticks = 0;
  for (const PidInput<float>& in : trajectory()) {
    c.update(in);
    h.update(in);
    const float s = h.terms().selective_factor;
    EXPECT_FLOAT_EQ(h.terms().p, c.terms().p);
    EXPECT_FLOAT_EQ(h.terms().i, c.terms().i);
    EXPECT_NEAR(h.terms().d, s * c.terms().d, 1e-5f);
    EXPECT_FLOAT_EQ(h.terms().brake, 0.0f);
    scaled_ticks += s < 1.0f ? 1 : 0;
  }
  EXPECT_GT(scaled_ticks, 50);  // the trajectory does reach errors where S < 1
}

TEST(Pid, BrakingAddsThePulseToTheOutput) {
  PidSettings s = gains(1.0f, 0.0f, 0.0f);
  s.brake = {0.05f, 1, 0.0f};
  Pid<float> pid;
  pid.configure(s);
  // Error 10 closing at 80 deg/s (measured rate +80 toward a set-point above).
  const float u = pid.update(with_rate(10.0f, 0.0f, 80.0f));
  EXPECT_NEAR(pid.terms().brake, -0.05f * 80.0f, 1e-4f);
  EXPECT_NEAR(u, 10.0f - 4.0f, 1e-4f);
  pid.update(with_rate(10.0f, 0.2f, 80.0f));
  EXPECT_FLOAT_EQ(pid.terms().brake, 0.0f);  // once per event
}

// Float and Q15.16 driven with the same recorded error sequence: the difference stays bounded.
TEST(Pid, FixedPointTracksFloatOnARecordedSequence) {
  PidSettings s = gains(6.0f, 0.5f, 0.05f);
  s.integral_limit = 60.0f;
  s.output_limit = 300.0f;
  s.d_cutoff_hz = 40.0f;
  s.selective = {true, 3.0f, 0.2f, 10.0f, 5.0f};
  s.brake = {0.02f, 1, 0.0f};
  Pid<float> pf;
  Pid<Q16> pq;
  pf.configure(s);
  pq.configure(s);
  float worst = 0.0f, sum_sq = 0.0f;
  const std::vector<PidInput<float>> seq = trajectory();
  for (const PidInput<float>& in : seq) {
    const float diff = pf.update(in) - pq.update(convert_input<Q16>(in)).to_float();
    worst = std::max(worst, std::fabs(diff));
    sum_sq += diff * diff;
  }
  // Outputs span +-300 deg/s; Q15.16 keeps them within 0.05 (worst) and 0.01 (RMS).
  EXPECT_LT(worst, 0.05f);
  EXPECT_LT(std::sqrt(sum_sq / static_cast<float>(seq.size())), 0.01f);
}

}  // namespace
}  // namespace swiftlet
