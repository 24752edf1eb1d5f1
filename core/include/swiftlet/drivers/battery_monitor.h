// BatteryMonitor: the battery's voltage from the ADC pin's calibrated millivolts and the divider,
// low-pass filtered (the motors' current makes it sag and ripple), with the cell count guessed
// from the first reading and a low / critical level per cell. LiPo thresholds: 3.5 V per cell under
// load is "land soon", 3.3 V "land now" (common practice for 1S-4S packs). A level is entered as
// soon as the filtered voltage crosses its threshold and left only hysteresis_v above it, so a
// pack hovering at a threshold, or sagging and recovering with the throttle, does not make the
// warning flicker.
#pragma once

#include <cstdint>

#include "swiftlet/control/low_pass.h"
#include "swiftlet/drivers/battery_level.h"

namespace swiftlet {

struct BatteryMonitorSettings {
  float divider = 2.0f;  // battery volts per pin volt
  float time_constant_s = 1.0f;
  float cell_full_v = 4.35f;  // above this per cell, count one more cell (LiHV 4.35 V)
  float cell_low_v = 3.5f;
  float cell_critical_v = 3.3f;
  float hysteresis_v = 0.1f;   // per cell, to leave a level
  float min_present_v = 2.5f;  // below this: no battery, or no divider wired
};

class BatteryMonitor {
 public:
  explicit BatteryMonitor(const BatteryMonitorSettings& s = {}) : s_(s) {}
  void update(float pin_mv, float dt_s);

  bool present() const { return cells_ > 0; }
  float volts() const { return volts_.value(); }
  int cells() const { return cells_; }
  float cell_volts() const { return cells_ > 0 ? volts() / static_cast<float>(cells_) : 0.0f; }
  BatteryLevel level() const { return level_; }  // kOk while no battery is sensed
  bool low() const { return level_ != BatteryLevel::kOk; }
  bool critical() const { return level_ == BatteryLevel::kCritical; }

 private:
  BatteryLevel level_for(float cell_v, float margin_v) const;
  void update_level();

  BatteryMonitorSettings s_;
  LowPass<float> volts_;
  int cells_ = 0;
  BatteryLevel level_ = BatteryLevel::kOk;
};

}  // namespace swiftlet
