// Waits at least `ms` milliseconds on the RTOS (at least one tick), for the register buses'
// start-up delays.
#pragma once

#include <cstdint>

#include "freertos/FreeRTOS.h"
#include "freertos/task.h"

namespace swiftlet::firmware {

inline void delay_at_least_ms(std::uint32_t ms) {
  const TickType_t ticks = pdMS_TO_TICKS(ms);
  vTaskDelay(ticks > 0 ? ticks : 1);
}

}  // namespace swiftlet::firmware
