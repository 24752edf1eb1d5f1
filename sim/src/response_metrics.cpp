#include "swiftlet/sim/response_metrics.h"

#include <algorithm>
#include <cmath>

namespace swiftlet::sim {

namespace {
// Indices of the samples with t0 <= t < t_end.
std::pair<std::size_t, std::size_t> window(const Series& s, double t0, double t_end) {
  const auto lo = std::lower_bound(s.t.begin(), s.t.end(), t0) - s.t.begin();
  const auto hi = std::lower_bound(s.t.begin(), s.t.end(), t_end) - s.t.begin();
  return {static_cast<std::size_t>(lo), static_cast<std::size_t>(hi)};
}

double mean(const Series& s, std::size_t lo, std::size_t hi) {
  double sum = 0;
  for (std::size_t i = lo; i < hi; ++i) sum += s.y[i];
  return hi > lo ? sum / static_cast<double>(hi - lo) : 0.0;
}

double last_outside(const Series& s, std::size_t lo, std::size_t hi, double centre, double band,
                    double t0) {
  for (std::size_t i = hi; i-- > lo;) {
    if (std::fabs(s.y[i] - centre) > band) return (i + 1 < hi ? s.t[i + 1] : s.t[i]) - t0;
  }
  return 0.0;
}
}  // namespace

StepMetrics step_metrics(const Series& s, double t0, double t_end, double y0, double r) {
  StepMetrics m;
  const auto [lo, hi] = window(s, t0, t_end);
  if (hi <= lo + 1) return m;
  const double a = r - y0;
  const std::size_t tail = hi - std::max<std::size_t>(1, (hi - lo) / 5);
  const double yf = mean(s, tail, hi);
  const double dir = a >= 0 ? 1.0 : -1.0;
  double t10 = -1, t90 = -1, peak = -1e300;
  for (std::size_t i = lo; i < hi; ++i) {
    const double progress = (s.y[i] - y0) * dir;
    if (t10 < 0 && progress >= 0.1 * std::fabs(a)) t10 = s.t[i];
    if (t90 < 0 && progress >= 0.9 * std::fabs(a)) t90 = s.t[i];
    peak = std::max(peak, s.y[i] * dir);
    const double dt = s.t[i + 1 < s.t.size() ? i + 1 : i] - s.t[i];
    const double e = std::fabs(r - s.y[i]);
    m.iae += e * dt;
    m.itae += (s.t[i] - t0) * e * dt;
  }
  m.rise_time = (t10 >= 0 && t90 >= 0) ? t90 - t10 : t_end - t0;
  m.overshoot_pct =
      std::fabs(a) > 0 ? std::max(0.0, 100.0 * (peak - yf * dir) / std::fabs(a)) : 0.0;
  m.settling_2pct = last_outside(s, lo, hi, yf, 0.02 * std::fabs(a), t0);
  m.settling_5pct = last_outside(s, lo, hi, yf, 0.05 * std::fabs(a), t0);
  m.steady_state_error = std::fabs(r - yf);
  return m;
}

DisturbanceMetrics disturbance_metrics(const Series& s, double t0, double t_end) {
  DisturbanceMetrics m;
  const auto [pre_lo, pre_hi] = window(s, t0 - 1.0, t0);
  const double base = mean(s, pre_lo, pre_hi);
  const auto [lo, hi] = window(s, t0, t_end);
  if (hi <= lo + 1) return m;
  std::size_t peak_i = lo;
  for (std::size_t i = lo; i < hi; ++i) {
    const double d = std::fabs(s.y[i] - base);
    if (d > m.peak) {
      m.peak = d;
      peak_i = i;
    }
    const double dt = s.t[i + 1 < s.t.size() ? i + 1 : i] - s.t[i];
    m.iae += d * dt;
    m.itae += (s.t[i] - t0) * d * dt;
  }
  m.time_to_peak = s.t[peak_i] - t0;
  m.settling_2pct = last_outside(s, lo, hi, base, 0.02 * m.peak, t0);
  m.settling_5pct = last_outside(s, lo, hi, base, 0.05 * m.peak, t0);
  int sign = 0;
  for (std::size_t i = peak_i; i < hi; ++i) {
    const double d = s.y[i] - base;
    if (std::fabs(d) <= 0.05 * m.peak) continue;
    const int now = d > 0 ? 1 : -1;
    if (sign != 0 && now != sign) ++m.oscillations;
    sign = now;
  }
  return m;
}

}  // namespace swiftlet::sim
