// The status LED on a GPIO; the pattern for each state is the core's (flight/status_pattern.h).
#pragma once

#include <cstdint>

#include "swiftlet/hal/comms_hal.h"

namespace swiftlet::firmware {

class StatusLed final : public hal::StatusLight {
 public:
  void open(int gpio, bool active_low);
  void show(StatusPattern p, std::uint32_t now_ms) override;

 private:
  int gpio_ = -1;
  bool active_low_ = false;
};

}  // namespace swiftlet::firmware
