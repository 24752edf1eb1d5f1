// MotorTest: the first bench test (disarmed, propellers off). Setting the parameters
// mot.test_motor (1-4, in the mixer's numbering) and mot.test_throttle spins that one motor for
// mot.test_time seconds, so a builder can check each motor's position and direction against the
// mixer diagram from the ground station's parameter panel (or `swiftlet link param set`).
// Only while disarmed and while the link is fresh; arming, a stale link or the time ending
// stops it, and the controller then puts mot.test_motor back to 0.
#pragma once

#include <cstdint>

#include "swiftlet/hal/motor_outputs.h"

namespace swiftlet {

class MotorTest {
 public:
  static constexpr float kMaxThrottle = 0.25f;  // enough to see it turn, not to fly a prop

  // motor 1..4 starts a spin of `duration_s` at `throttle` (clamped); 0 stops.
  void request(int motor, float throttle, float duration_s, std::uint64_t now_us);
  // The motor outputs while disarmed: the test motor, or all stopped.
  MotorOutputs outputs(std::uint64_t now_us, bool link_fresh);
  bool running() const { return motor_ != 0; }
  // True once, when a spin has ended (time, link or stop): the caller clears the request.
  bool take_finished();

 private:
  int motor_ = 0;
  float throttle_ = 0.0f;
  std::uint64_t until_us_ = 0;
  bool finished_ = false;
};

}  // namespace swiftlet
