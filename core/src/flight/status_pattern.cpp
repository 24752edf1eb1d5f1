#include "swiftlet/flight/status_pattern.h"

namespace swiftlet {

StatusPattern status_pattern(const FlightTelemetry& t, bool imu_ok, bool battery_low) {
  if (!imu_ok) return StatusPattern::kFault;
  switch (t.state) {
    case FlightState::kFailsafe:
      return StatusPattern::kFailsafe;
    case FlightState::kArmed:
      return battery_low ? StatusPattern::kArmedLowBattery : StatusPattern::kArmed;
    case FlightState::kDisarmed:
      break;
  }
  if (t.arm_refusal == ArmRefusal::kNoLink) return StatusPattern::kNoLink;
  return t.arm_refusal == ArmRefusal::kNone ? StatusPattern::kReady : StatusPattern::kCannotArm;
}

bool status_led_on(StatusPattern p, std::uint32_t now_ms) {
  const std::uint32_t in_second = now_ms % 1000;
  switch (p) {
    case StatusPattern::kFault:
      return in_second < 480 && (in_second % 160) < 60;  // three flashes
    case StatusPattern::kNoLink:
      return (now_ms % 2000) < 1000;
    case StatusPattern::kCannotArm:
      return in_second < 500;
    case StatusPattern::kReady:
      return in_second < 80;
    case StatusPattern::kArmed:
      return true;
    case StatusPattern::kFailsafe:
      return (now_ms % 200) < 100;
    case StatusPattern::kArmedLowBattery:
      return in_second >= 120;
  }
  return false;
}

}  // namespace swiftlet
