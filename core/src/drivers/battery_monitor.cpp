#include "swiftlet/drivers/battery_monitor.h"

namespace swiftlet {

void BatteryMonitor::update(float pin_mv, float dt_s) {
  if (!(pin_mv >= 0.0f)) return;  // NaN or negative: a failed reading, keep the last value
  const float v = pin_mv * 1e-3f * s_.divider;
  if (cells_ == 0) {
    volts_.reset(v);
    // The first reading after plugging in is at rest, so cells x full voltage bounds it.
    if (v >= s_.min_present_v) cells_ = static_cast<int>(v / s_.cell_full_v) + 1;
    return;
  }
  volts_.set_alpha(dt_s > 0.0f ? dt_s / (s_.time_constant_s + dt_s) : 0.0f);  // PT1 with tau
  volts_.apply(v);
}

}  // namespace swiftlet
