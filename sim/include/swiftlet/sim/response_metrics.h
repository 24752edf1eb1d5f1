// Response metrics for the control experiments, defined as in sim_control_anchors.md §3.1-3.2
// (amplitude-normalised bands, stated explicitly because MATLAB's stepinfo differs):
//
// Step from y0 to reference r at t0, window [t0, t_end], A = r - y0, y_f = mean of y over the
// last 20 % of the window:
//   rise time     10 % -> 90 % of A (first crossings)
//   overshoot     100 (max y - y_f) / A for A > 0, mirrored for A < 0 (0 if never past y_f)
//   settling      last time |y - y_f| > delta |A| (delta = 0.02 or 0.05), minus t0
//   ss error      |r - y_f|
//   IAE, ITAE     integral of |r - y| and (t - t0) |r - y| over the window
//
// Disturbance at t0 on a held reference r (pre-disturbance mean y_pre over the second before):
//   peak          max |y - y_pre| and its time
//   settling      last time |y - y_pre| > delta * peak, minus t0
//   oscillations  sign changes of (y - y_pre) after the peak with excursion beyond the 5 % band
//   IAE, ITAE     of (y - y_pre)
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace swiftlet::sim {

struct Series {
  std::vector<double> t, y;
};

struct StepMetrics {
  double rise_time = 0, overshoot_pct = 0, settling_2pct = 0, settling_5pct = 0;
  double steady_state_error = 0, iae = 0, itae = 0;
};

struct DisturbanceMetrics {
  double peak = 0, time_to_peak = 0, settling_2pct = 0, settling_5pct = 0;
  double iae = 0, itae = 0;
  int oscillations = 0;
};

// Nearest-rank percentile (p in [0, 1]) of a sample: the smallest value with at least p of the
// samples at or below it. Empty input gives 0.
template <typename T>
T nearest_rank(std::vector<T> v, double p) {
  if (v.empty()) return T{};
  const double rank = std::ceil(p * static_cast<double>(v.size()));
  const auto k = static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(v.size()))) - 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

StepMetrics step_metrics(const Series& s, double t0, double t_end, double y0, double reference);
DisturbanceMetrics disturbance_metrics(const Series& s, double t0, double t_end);

}  // namespace swiftlet::sim
