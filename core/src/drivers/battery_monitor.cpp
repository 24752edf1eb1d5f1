#include "swiftlet/drivers/battery_monitor.h"

namespace swiftlet {

void BatteryMonitor::update(float pin_mv, float dt_s) {
  if (!(pin_mv >= 0.0f)) return;  // NaN or negative: a failed reading, keep the last value
  const float v = pin_mv * 1e-3f * s_.divider;
  if (cells_ == 0) {
    volts_.reset(v);
    // The first reading after plugging in is at rest, so cells x full voltage bounds it.
    if (v >= s_.min_present_v) cells_ = static_cast<int>(v / s_.cell_full_v) + 1;
    update_level();
    return;
  }
  volts_.set_alpha(dt_s > 0.0f ? dt_s / (s_.time_constant_s + dt_s) : 0.0f);  // PT1 with tau
  volts_.apply(v);
  update_level();
}

BatteryLevel BatteryMonitor::level_for(float cell_v, float margin_v) const {
  if (cell_v < s_.cell_critical_v + margin_v) return BatteryLevel::kCritical;
  if (cell_v < s_.cell_low_v + margin_v) return BatteryLevel::kLow;
  return BatteryLevel::kOk;
}

void BatteryMonitor::update_level() {
  if (!present()) {
    level_ = BatteryLevel::kOk;
    return;
  }
  const float cell = cell_volts();
  const BatteryLevel now = level_for(cell, 0.0f);
  if (now >= level_) {
    level_ = now;  // worse (or the same): at once
    return;
  }
  // Better: only as far as the voltage clears each threshold by the hysteresis.
  const BatteryLevel cleared = level_for(cell, s_.hysteresis_v);
  if (cleared < level_) level_ = cleared;
}

}  // namespace swiftlet
