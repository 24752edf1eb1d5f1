// WakeSupervisor: which clock wakes the control task. With the IMU's data-ready line wired the
// loop follows the IMU: each sample is used as it is made, not up to a period later as when a
// free-running timer beats against the IMU's own clock (Betaflight, ESP-FC and the Crazyflie
// run from the gyro's interrupt for this reason). When data-ready stops -- a broken wire, a chip
// that reset -- the platform's wait times out; after kMissesToFallBack consecutive misses the
// supervisor moves the loop to the timer for the rest of the run, once, and the loop statistics
// say so (the comms task announces it).
//
// The platform's loop (firmware control_task.cpp, the simulator's control thread):
//   wait for the wake-up, at most timeout_us()  ->  if (on_wait(woken)) start the timer
//   ->  if woken: stamp the IMU read with the data-ready time, step the control task
#pragma once

#include <cstdint>

#include "swiftlet/timing/loop_stats.h"

namespace swiftlet {

class WakeSupervisor {
 public:
  static constexpr int kMissesToFallBack = 3;
  // the timer stopped: the watchdog's case
  static constexpr std::uint64_t kTimerTimeoutUs = 100'000;

  void start(WakeSource wanted, float rate_hz);

  WakeSource source() const { return source_; }
  bool fell_back() const { return fell_back_; }
  // How long the platform waits for the next wake-up before reporting a miss: two periods from
  // data-ready, kTimerTimeoutUs from the timer.
  std::uint64_t timeout_us() const {
    return source_ == WakeSource::kDataReady ? 2 * period_us_ : kTimerTimeoutUs;
  }
  // A wait ended, woken or timed out. True exactly once: data-ready has stopped, start the timer.
  bool on_wait(bool woken);
  std::uint32_t misses() const { return misses_; }

 private:
  WakeSource source_ = WakeSource::kTimer;
  std::uint64_t period_us_ = 2500;
  int consecutive_ = 0;
  std::uint32_t misses_ = 0;
  bool fell_back_ = false;
};

// A 64-bit time from a 32-bit microsecond stamp taken at most ~71 minutes before `now_us` (an
// interrupt stores 32 bits: lock-free on a 32-bit core, where a 64-bit store is not).
inline std::uint64_t widen_us(std::uint64_t now_us, std::uint32_t stamp_us) {
  return now_us - static_cast<std::uint32_t>(static_cast<std::uint32_t>(now_us) - stamp_us);
}

}  // namespace swiftlet
