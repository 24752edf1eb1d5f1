// hal::Clock on esp_timer_get_time(): microseconds since boot, 64-bit, monotonic.
#pragma once

#include "esp_timer.h"
#include "swiftlet/hal/hal.h"

namespace swiftlet::firmware {

class EspClock final : public hal::Clock {
 public:
  // +1 s so that 0, which the core reads as "never", cannot occur.
  std::uint64_t now_us() const override {
    return static_cast<std::uint64_t>(esp_timer_get_time()) + 1'000'000u;
  }
};

}  // namespace swiftlet::firmware
