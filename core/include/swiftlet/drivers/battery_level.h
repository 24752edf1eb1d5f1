// How much flight the battery has left, as the pilot is told it: ok, low ("land soon"),
// critical ("land now"). Set by BatteryMonitor (battery_monitor.h), sent in every telemetry
// snapshot (link/messages.h).
#pragma once

#include <cstdint>

namespace swiftlet {

enum class BatteryLevel : std::uint8_t { kOk, kLow, kCritical };  // ordered: worse is larger

constexpr const char* to_string(BatteryLevel level) {
  return level == BatteryLevel::kCritical ? "critical" : level == BatteryLevel::kLow ? "low" : "ok";
}

}  // namespace swiftlet
