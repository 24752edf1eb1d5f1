// RateScheduler: slower tasks run on whole multiples of the control tick (400 Hz base:
// 200 Hz every 2nd tick, 50 Hz every 8th, ...). The tick itself comes from the platform
// (hardware timer on the S3, lockstep in the simulator); this only decides what is due.
#pragma once

#include <cstdint>

namespace swiftlet {

class RateScheduler {
 public:
  static constexpr int kMaxTasks = 8;

  void configure(float base_rate_hz) {
    base_rate_hz_ = base_rate_hz;
    task_count_ = 0;
    tick_ = 0;
  }

  // Registers a task at `rate_hz` (rounded to base / n, at most the base rate); returns its id
  // or -1 when full.
  int add_task(float rate_hz) {
    if (task_count_ >= kMaxTasks || rate_hz <= 0.0f) return -1;
    divisors_[task_count_] = divisor_for(rate_hz);
    return task_count_++;
  }

  void set_rate(int task, float rate_hz) {
    if (task < 0 || task >= task_count_ || rate_hz <= 0.0f) return;
    divisors_[task] = divisor_for(rate_hz);
  }

  void advance() { ++tick_; }  // once per control tick, after the tasks ran
  bool due(int task) const {
    return task >= 0 && task < task_count_ && tick_ % divisors_[task] == 0;
  }
  float task_rate_hz(int task) const {
    return task >= 0 && task < task_count_ ? base_rate_hz_ / static_cast<float>(divisors_[task])
                                           : 0.0f;
  }
  std::uint64_t tick() const { return tick_; }

 private:
  std::uint32_t divisor_for(float rate_hz) const {
    const float ratio = base_rate_hz_ / rate_hz;
    return ratio < 1.0f ? 1u : static_cast<std::uint32_t>(ratio + 0.5f);
  }

  float base_rate_hz_ = 400.0f;
  std::uint32_t divisors_[kMaxTasks] = {};
  int task_count_ = 0;
  std::uint64_t tick_ = 0;
};

}  // namespace swiftlet
