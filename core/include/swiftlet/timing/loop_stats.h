// LoopStats: how well the control loop keeps its rate, from the tick timestamps it is given.
//
// Jitter is |period - nominal period| per tick. Over each window (default one second of ticks)
// it keeps a histogram with 1 us bins up to kJitterBins - 1 us (beyond that one overflow bin and
// the exact maximum), from which min/p50/p99/max are read without sorting or heap.
// An overrun is a tick whose work took longer than the nominal period, or a period longer than
// 1.5 nominal periods (a deadline was missed).
//
// Sample age: how old the IMU sample is when the tick uses it (tick start - the sample's
// measurement time), when the platform knows that time (the data-ready interrupt's timestamp;
// ImuSample::measured). Woken by the timer, the IMU's clock beats against the timer's and the age
// wanders over a whole sample period; woken by data-ready, it is the wake-up latency.
#pragma once

#include <cstdint>

#include "swiftlet/timing/us_histogram.h"

namespace swiftlet {

// What wakes the control task: a timer at the control rate, or the IMU's data-ready interrupt.
enum class WakeSource : std::uint8_t { kTimer, kDataReady };
const char* to_string(WakeSource s);

struct LoopTiming {
  float rate_hz = 0.0f;  // achieved rate over the last complete window
  std::uint32_t jitter_min_us = 0;
  std::uint32_t jitter_p50_us = 0;
  std::uint32_t jitter_p99_us = 0;
  std::uint32_t jitter_max_us = 0;
  std::uint32_t exec_max_us = 0;  // longest step in the window
  std::uint32_t overruns = 0;     // since start
  std::uint32_t windows = 0;      // complete windows so far (0: figures not yet valid)
  WakeSource wake = WakeSource::kTimer;
  bool sample_age_known = false;  // the window had samples with a measured time
  std::uint32_t sample_age_p50_us = 0;
  std::uint32_t sample_age_p99_us = 0;
};

class LoopStats {
 public:
  static constexpr std::size_t kJitterBins = 1024;  // 1 us each
  static constexpr std::size_t kAgeBins = 1024;     // 4 us each: up to 4 ms (a period at 250 Hz)

  void configure(float nominal_rate_hz, std::uint32_t window_ticks);
  void reset();

  void on_tick(std::uint64_t now_us);        // once per control tick, at its start
  void on_execution(std::uint32_t busy_us);  // how long the tick's work took
  void on_sample_age(std::uint32_t age_us);  // the tick's IMU sample, when its time is known
  void set_wake_source(WakeSource s) { published_.wake = s; }

  const LoopTiming& timing() const { return published_; }
  // Achieved rate at least `min_ratio` of nominal over the last window.
  bool rate_ok(float min_ratio) const;
  float nominal_rate_hz() const { return nominal_rate_hz_; }

 private:
  void close_window(std::uint64_t now_us);

  float nominal_rate_hz_ = 400.0f;
  std::uint32_t nominal_period_us_ = 2500;
  std::uint32_t late_period_us_ = 3750;
  std::uint32_t window_ticks_ = 400;

  std::uint64_t last_tick_us_ = 0;
  std::uint64_t window_start_us_ = 0;
  bool started_ = false;
  std::uint32_t periods_in_window_ = 0;
  std::uint32_t exec_max_ = 0;
  std::uint32_t overruns_ = 0;
  UsHistogram<kJitterBins> jitter_;
  UsHistogram<kAgeBins, 4> age_;
  LoopTiming published_;
};

}  // namespace swiftlet
