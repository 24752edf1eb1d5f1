#include "esp_battery.h"

#include "esp_adc/adc_cali_scheme.h"

namespace swiftlet::firmware {

bool EspBattery::open(int gpio) {
  if (gpio < 0) return false;
  adc_unit_t unit{};
  if (adc_oneshot_io_to_channel(gpio, &unit, &channel_) != ESP_OK || unit != ADC_UNIT_1)
    return false;
  adc_oneshot_unit_init_cfg_t init{};
  init.unit_id = ADC_UNIT_1;  // ADC2 is shared with Wi-Fi
  if (adc_oneshot_new_unit(&init, &unit_) != ESP_OK) return false;
  adc_oneshot_chan_cfg_t chan{};
  chan.atten = ADC_ATTEN_DB_12;  // up to ~3.1 V at the pin
  chan.bitwidth = ADC_BITWIDTH_DEFAULT;
  if (adc_oneshot_config_channel(unit_, channel_, &chan) != ESP_OK) return false;
  adc_cali_curve_fitting_config_t cal{};
  cal.unit_id = ADC_UNIT_1;
  cal.chan = channel_;
  cal.atten = ADC_ATTEN_DB_12;
  cal.bitwidth = ADC_BITWIDTH_DEFAULT;
  return adc_cali_create_scheme_curve_fitting(&cal, &cali_) == ESP_OK;
}

bool EspBattery::read_mv(float& pin_mv) {
  int raw = 0, mv = 0;
  if (unit_ == nullptr || adc_oneshot_read(unit_, channel_, &raw) != ESP_OK) return false;
  if (adc_cali_raw_to_voltage(cali_, raw, &mv) != ESP_OK) return false;
  pin_mv = static_cast<float>(mv);
  return true;
}

}  // namespace swiftlet::firmware
