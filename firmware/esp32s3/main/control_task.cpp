// The control task, pinned to core 1 at the highest application priority. A GPTimer alarm
// wakes it every control period (its interrupt is allocated on the core that registers the
// callback, so it is created here, on core 1); each wake runs one step of the core's control
// task body (runtime/control_task.h: FlightLoop tick, then queued parameter changes). Between
// wakes it blocks, so core 1's idle task runs and the task watchdog is fed.
#include "drone.h"
#include "driver/gptimer.h"
#include "esp_attr.h"
#include "esp_log.h"
#include "esp_task_wdt.h"
#include "freertos/FreeRTOS.h"
#include "freertos/task.h"

namespace swiftlet::firmware {

namespace {
constexpr const char* kTag = "control";
// After this many ticks in a row that found the next wake-up already pending (overruns), the
// task sleeps one RTOS tick so the idle task and the watchdog still run; the loop statistics
// (jitter, overruns) show it in telemetry.
constexpr int kMaxBackToBack = 50;

bool IRAM_ATTR on_alarm(gptimer_handle_t, const gptimer_alarm_event_data_t*, void* task) {
  BaseType_t woken = pdFALSE;
  vTaskNotifyGiveFromISR(static_cast<TaskHandle_t>(task), &woken);
  return woken == pdTRUE;
}
}  // namespace

void control_task(void* arg) {
  Drone& d = *static_cast<Drone*>(arg);
  const float rate_hz = d.control.rate_hz();  // started in boot(), before the comms task runs
  const auto period_us = static_cast<std::uint64_t>(1e6f / rate_hz);
  gptimer_handle_t timer = nullptr;
  gptimer_config_t tc{};
  tc.clk_src = GPTIMER_CLK_SRC_DEFAULT;
  tc.direction = GPTIMER_COUNT_UP;
  tc.resolution_hz = 1'000'000;
  ESP_ERROR_CHECK(gptimer_new_timer(&tc, &timer));
  gptimer_event_callbacks_t callbacks{};
  callbacks.on_alarm = on_alarm;
  ESP_ERROR_CHECK(gptimer_register_event_callbacks(timer, &callbacks, xTaskGetCurrentTaskHandle()));
  gptimer_alarm_config_t alarm{};
  alarm.alarm_count = period_us;
  alarm.reload_count = 0;
  alarm.flags.auto_reload_on_alarm = true;
  ESP_ERROR_CHECK(gptimer_set_alarm_action(timer, &alarm));
  ESP_ERROR_CHECK(gptimer_enable(timer));
  ESP_ERROR_CHECK(esp_task_wdt_add(nullptr));
  ESP_ERROR_CHECK(gptimer_start(timer));
  ESP_LOGI(kTag, "%.0f Hz on core %d", static_cast<double>(rate_hz), xPortGetCoreID());

  int back_to_back = 0;
  for (;;) {
    // The timer's notification; 100 ms without one means the timer stopped: the motors then
    // hold their last command only until the watchdog resets the chip.
    const std::uint32_t pending = ulTaskNotifyTake(pdTRUE, pdMS_TO_TICKS(100));
    if (pending == 0) continue;
    d.control.step();
    esp_task_wdt_reset();
    back_to_back = pending > 1 ? back_to_back + 1 : 0;
    if (back_to_back >= kMaxBackToBack) {
      back_to_back = 0;
      vTaskDelay(1);
    }
  }
}

}  // namespace swiftlet::firmware
