// The drone's log lines (ESP_LOG, tag "drone") and reboot (esp_restart) for the core's tasks.
#pragma once

#include "swiftlet/hal/comms_hal.h"

namespace swiftlet::firmware {

class EspSystem final : public hal::System {
 public:
  void log(hal::LogLevel level, const char* text) override;
  void reboot() override;  // after 100 ms, so the log line before it reaches the console
};

}  // namespace swiftlet::firmware
