#include "swiftlet/sim/response_metrics.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "swiftlet/sim/jitter_histogram.h"

namespace swiftlet::sim {
namespace {

// First-order step y = A (1 - e^{-t/tau}): rise time tau ln 9, no overshoot, 2 % settling
// tau ln 50, 5 % settling tau ln 20, IAE = A tau.
TEST(ResponseMetrics, FirstOrderStepMatchesClosedForm) {
  const double tau = 0.1, a = 10.0;
  Series s;
  for (int i = 0; i <= 30000; ++i) {
    const double t = i * 1e-4;
    s.t.push_back(t);
    s.y.push_back(a * (1 - std::exp(-t / tau)));
  }
  const StepMetrics m = step_metrics(s, 0.0, 3.0, 0.0, a);
  EXPECT_NEAR(m.rise_time, tau * std::log(9.0), 2e-4);
  EXPECT_NEAR(m.overshoot_pct, 0.0, 1e-6);
  EXPECT_NEAR(m.settling_2pct, tau * std::log(50.0), 2e-4);
  EXPECT_NEAR(m.settling_5pct, tau * std::log(20.0), 2e-4);
  EXPECT_NEAR(m.iae, a * tau, 1e-3);
  EXPECT_NEAR(m.steady_state_error, 0.0, 1e-6);
}

// Underdamped second order, zeta = 0.3: overshoot exp(-pi zeta / sqrt(1 - zeta^2)) = 37.2 %.
TEST(ResponseMetrics, SecondOrderOvershootAndNegativeSteps) {
  const double zeta = 0.3, wn = 20.0, wd = wn * std::sqrt(1 - zeta * zeta);
  Series s;
  for (int i = 0; i <= 40000; ++i) {
    const double t = i * 1e-4;
    const double y =
        1 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
    s.t.push_back(t);
    s.y.push_back(-5.0 * y);  // a step to -5
  }
  const StepMetrics m = step_metrics(s, 0.0, 4.0, 0.0, -5.0);
  EXPECT_NEAR(m.overshoot_pct, 100 * std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta)), 0.1);
  EXPECT_GT(m.settling_2pct, m.settling_5pct);
}

TEST(ResponseMetrics, DisturbanceDecayingOscillation) {
  Series s;
  for (int i = 0; i <= 40000; ++i) {
    const double t = i * 1e-4;  // disturbance at t = 1 s on a baseline of 2
    const double d = t < 1.0 ? 0.0 : 8.0 * std::exp(-3.0 * (t - 1.0)) * std::sin(10.0 * (t - 1.0));
    s.t.push_back(t);
    s.y.push_back(2.0 + d);
  }
  const DisturbanceMetrics m = disturbance_metrics(s, 1.0, 4.0);
  // Peak of 8 e^{-3t} sin(10t): at tan(10t) = 10/3.
  const double tp = std::atan(10.0 / 3.0) / 10.0;
  EXPECT_NEAR(m.time_to_peak, tp, 2e-4);
  EXPECT_NEAR(m.peak, 8 * std::exp(-3 * tp) * std::sin(10 * tp), 1e-3);
  // Lobes beyond 5 % of the peak: e^{-3 t} sin(10t) passes 0.05*peak until ~t = ln(1/0.05*...)/3.
  EXPECT_GE(m.oscillations, 2);
  EXPECT_LE(m.oscillations, 4);
  EXPECT_GT(m.settling_2pct, m.settling_5pct);
}

// The whole-run jitter histogram gives the same percentiles as the nearest rank of the samples
// it replaced, and the exact maximum beyond its last bin.
TEST(JitterHistogram, PercentilesMatchTheNearestRankOfTheSamples) {
  std::mt19937 rng(7);
  std::exponential_distribution<double> jitter(1.0 / 40.0);
  std::vector<std::uint32_t> samples;
  JitterHistogram h;
  EXPECT_EQ(h.percentile(0.5), 0u);
  for (int i = 0; i < 20000; ++i) {
    const auto us = static_cast<std::uint32_t>(jitter(rng));
    samples.push_back(us);
    h.add(us);
  }
  for (const double p : {0.0, 0.01, 0.5, 0.9, 0.99, 0.999, 1.0}) {
    EXPECT_EQ(h.percentile(p), nearest_rank(samples, p)) << p;
  }
  h.add(250000);  // a 0.25 s stall: past the last bin
  EXPECT_EQ(h.max(), 250000u);
  EXPECT_EQ(h.percentile(1.0), 250000u);
  EXPECT_EQ(h.count(), 20001u);
}

}  // namespace
}  // namespace swiftlet::sim
