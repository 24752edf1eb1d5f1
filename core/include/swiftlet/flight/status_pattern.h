// The status LED's pattern for what the drone is doing, so a builder can read the state from
// across the room without a laptop. One LED, on/off as a function of time:
//   fault (IMU failed)      three quick flashes every second
//   no link                 slow blink, 1 s on, 1 s off
//   disarmed, cannot arm    0.5 s on, 0.5 s off
//   disarmed, ready to arm  a short flash every second
//   armed                   on
//   failsafe                fast blink, 5 Hz
//   battery low (armed)     on, with a short dark gap every second
#pragma once

#include <cstdint>

#include "swiftlet/flight/flight_telemetry.h"

namespace swiftlet {

enum class StatusPattern : std::uint8_t {
  kFault,
  kNoLink,
  kCannotArm,
  kReady,
  kArmed,
  kFailsafe,
  kArmedLowBattery
};

StatusPattern status_pattern(const FlightTelemetry& t, bool imu_ok, bool battery_low);
bool status_led_on(StatusPattern p, std::uint32_t now_ms);

}  // namespace swiftlet
