#include "esp_system_port.h"

#include "esp_log.h"
#include "esp_system.h"
#include "freertos/FreeRTOS.h"
#include "freertos/task.h"

namespace swiftlet::firmware {

namespace {
constexpr const char* kTag = "drone";
}

void EspSystem::log(hal::LogLevel level, const char* text) {
  switch (level) {
    case hal::LogLevel::kError:
      ESP_LOGE(kTag, "%s", text);
      return;
    case hal::LogLevel::kWarning:
      ESP_LOGW(kTag, "%s", text);
      return;
    case hal::LogLevel::kInfo:
      ESP_LOGI(kTag, "%s", text);
      return;
  }
}

void EspSystem::reboot() {
  vTaskDelay(pdMS_TO_TICKS(100));
  esp_restart();
}

}  // namespace swiftlet::firmware
