#include "swiftlet/flight/motor_test.h"

namespace swiftlet {

void MotorTest::request(int motor, float throttle, float duration_s, std::uint64_t now_us) {
  if (motor < 1 || motor > kMotorCount || !(throttle > 0.0f) || !(duration_s > 0.0f)) {
    if (motor_ != 0) finished_ = true;
    motor_ = 0;
    return;
  }
  motor_ = motor;
  throttle_ = throttle < kMaxThrottle ? throttle : kMaxThrottle;
  until_us_ = now_us + static_cast<std::uint64_t>(duration_s * 1e6f);
}

MotorOutputs MotorTest::outputs(std::uint64_t now_us, bool link_fresh) {
  MotorOutputs out = MotorOutputs::stopped();
  if (motor_ == 0) return out;
  if (!link_fresh || now_us >= until_us_) {
    motor_ = 0;
    finished_ = true;
    return out;
  }
  out.command[static_cast<std::size_t>(motor_ - 1)] = throttle_;
  return out;
}

bool MotorTest::take_finished() {
  const bool f = finished_;
  finished_ = false;
  return f;
}

}  // namespace swiftlet
