#include "status_led.h"

#include "driver/gpio.h"

namespace swiftlet::firmware {

void StatusLed::open(int gpio, bool active_low) {
  gpio_ = gpio;
  active_low_ = active_low;
  if (gpio_ < 0) return;
  gpio_reset_pin(static_cast<gpio_num_t>(gpio_));
  gpio_set_direction(static_cast<gpio_num_t>(gpio_), GPIO_MODE_OUTPUT);
}

void StatusLed::show(StatusPattern p, std::uint32_t now_ms) {
  if (gpio_ < 0) return;
  const bool on = status_led_on(p, now_ms);
  gpio_set_level(static_cast<gpio_num_t>(gpio_), on != active_low_ ? 1 : 0);
}

}  // namespace swiftlet::firmware
