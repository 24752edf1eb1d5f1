// LoopStats: how well the control loop keeps its rate, from the tick timestamps it is given.
//
// Jitter is |period - nominal period| per tick. Over each window (default one second of ticks)
// it keeps a histogram with 1 us bins up to kJitterBins - 1 us (beyond that one overflow bin and
// the exact maximum), from which min/p50/p99/max are read without sorting or heap.
// An overrun is a tick whose work took longer than the nominal period, or a period longer than
// 1.5 nominal periods (a deadline was missed).
#pragma once

#include <cstdint>

namespace swiftlet {

struct LoopTiming {
  float rate_hz = 0.0f;          // achieved rate over the last complete window
  std::uint32_t jitter_min_us = 0;
  std::uint32_t jitter_p50_us = 0;
  std::uint32_t jitter_p99_us = 0;
  std::uint32_t jitter_max_us = 0;
  std::uint32_t exec_max_us = 0;  // longest step in the window
  std::uint32_t overruns = 0;     // since start
  std::uint32_t windows = 0;      // complete windows so far (0: figures not yet valid)
};

class LoopStats {
 public:
  static constexpr int kJitterBins = 1024;

  void configure(float nominal_rate_hz, std::uint32_t window_ticks);
  void reset();

  void on_tick(std::uint64_t now_us);            // once per control tick, at its start
  void on_execution(std::uint32_t busy_us);      // how long the tick's work took

  const LoopTiming& timing() const { return published_; }
  // Achieved rate at least `min_ratio` of nominal over the last window.
  bool rate_ok(float min_ratio) const;
  float nominal_rate_hz() const { return nominal_rate_hz_; }

 private:
  void close_window(std::uint64_t now_us);
  std::uint32_t percentile(std::uint32_t count_at_or_below) const;

  float nominal_rate_hz_ = 400.0f;
  std::uint32_t nominal_period_us_ = 2500;
  std::uint32_t late_period_us_ = 3750;
  std::uint32_t window_ticks_ = 400;

  std::uint64_t last_tick_us_ = 0;
  std::uint64_t window_start_us_ = 0;
  bool started_ = false;
  std::uint32_t periods_in_window_ = 0;
  std::uint32_t jitter_min_ = 0;
  std::uint32_t jitter_max_ = 0;
  std::uint32_t exec_max_ = 0;
  std::uint32_t overruns_ = 0;
  std::uint16_t histogram_[kJitterBins] = {};
  LoopTiming published_;
};

}  // namespace swiftlet
