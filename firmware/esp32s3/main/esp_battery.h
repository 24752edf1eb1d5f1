// The battery voltage pin through the ADC oneshot driver with curve-fitting calibration
// (esp_adc/adc_oneshot.h, esp_adc/adc_cali_scheme.h); the filtering and thresholds are the
// core's BatteryMonitor.
#pragma once

#include "esp_adc/adc_cali.h"
#include "esp_adc/adc_oneshot.h"
#include "swiftlet/hal/comms_hal.h"

namespace swiftlet::firmware {

class EspBattery final : public hal::BatterySensor {
 public:
  bool open(int gpio);                   // false: no pin configured, or not an ADC1 pin
  bool read_mv(float& pin_mv) override;  // calibrated millivolts at the pin

 private:
  adc_oneshot_unit_handle_t unit_ = nullptr;
  adc_cali_handle_t cali_ = nullptr;
  adc_channel_t channel_{};
};

}  // namespace swiftlet::firmware
