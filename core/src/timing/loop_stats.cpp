#include "swiftlet/timing/loop_stats.h"

namespace swiftlet {

const char* to_string(WakeSource s) {
  switch (s) {
    case WakeSource::kTimer:
      return "timer";
    case WakeSource::kDataReady:
      return "IMU data-ready";
  }
  return "?";
}

void LoopStats::configure(float nominal_rate_hz, std::uint32_t window_ticks) {
  nominal_rate_hz_ = nominal_rate_hz > 0.0f ? nominal_rate_hz : 400.0f;
  nominal_period_us_ = static_cast<std::uint32_t>(1.0e6f / nominal_rate_hz_ + 0.5f);
  late_period_us_ = nominal_period_us_ + nominal_period_us_ / 2;
  // The histogram counts are 16-bit.
  window_ticks_ = window_ticks == 0 ? 1 : (window_ticks > 65535 ? 65535 : window_ticks);
  reset();
}

void LoopStats::reset() {
  started_ = false;
  periods_in_window_ = 0;
  exec_max_ = 0;
  overruns_ = 0;
  jitter_.clear();
  age_.clear();
  const WakeSource wake = published_.wake;
  published_ = {};
  published_.wake = wake;
}

void LoopStats::on_tick(std::uint64_t now_us) {
  if (!started_) {
    started_ = true;
    last_tick_us_ = now_us;
    window_start_us_ = now_us;
    return;
  }
  // A clock that steps backwards gives period 0: counted as jitter, never as a huge number.
  const std::uint64_t period64 = now_us > last_tick_us_ ? now_us - last_tick_us_ : 0;
  last_tick_us_ = now_us;
  const std::uint32_t period =
      period64 > 0xFFFFFFFFull ? 0xFFFFFFFFu : static_cast<std::uint32_t>(period64);
  const std::uint32_t jitter =
      period > nominal_period_us_ ? period - nominal_period_us_ : nominal_period_us_ - period;
  if (period > late_period_us_) ++overruns_;

  jitter_.add(jitter);
  if (++periods_in_window_ >= window_ticks_) close_window(now_us);
}

void LoopStats::on_execution(std::uint32_t busy_us) {
  if (busy_us > exec_max_) exec_max_ = busy_us;
  if (busy_us > nominal_period_us_) ++overruns_;
  published_.overruns = overruns_;
}

void LoopStats::on_sample_age(std::uint32_t age_us) {
  if (age_.count() < 65535) age_.add(age_us);  // at most one per tick: bounded by the window
}

void LoopStats::close_window(std::uint64_t now_us) {
  const std::uint64_t elapsed = now_us - window_start_us_;
  published_.rate_hz =
      elapsed > 0 ? static_cast<float>(periods_in_window_) * 1.0e6f / static_cast<float>(elapsed)
                  : 0.0f;
  published_.jitter_min_us = jitter_.min();
  published_.jitter_max_us = jitter_.max();
  // Nearest-rank percentiles: the smallest value with at least p % of samples at or below it.
  published_.jitter_p50_us = jitter_.percentile(50);
  published_.jitter_p99_us = jitter_.percentile(99);
  published_.sample_age_known = age_.count() > 0;
  published_.sample_age_p50_us = age_.percentile(50);
  published_.sample_age_p99_us = age_.percentile(99);
  published_.exec_max_us = exec_max_;
  published_.overruns = overruns_;
  ++published_.windows;

  jitter_.clear();
  age_.clear();
  periods_in_window_ = 0;
  exec_max_ = 0;
  window_start_us_ = now_us;
}

bool LoopStats::rate_ok(float min_ratio) const {
  return published_.windows > 0 && published_.rate_hz >= min_ratio * nominal_rate_hz_;
}

}  // namespace swiftlet
