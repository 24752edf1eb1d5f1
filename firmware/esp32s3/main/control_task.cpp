// The control task, pinned to core 1 at the highest application priority. What wakes it is the
// core's WakeSupervisor's (timing/wake_supervisor.h): the IMU's data-ready interrupt when its INT
// pin is wired (CONFIG_SWIFTLET_IMU_INT_GPIO, the chip set to sample at ctl.rate_hz), else a
// GPTimer alarm every control period; when data-ready stops, the timer from then on. Both
// interrupts are allocated on the core that registers them (GPTimer: the caller's core; GPIO:
// the core of the first gpio_install_isr_service, esp_driver_gpio/src/gpio.c), so they are set
// up here, on core 1. Each wake runs one step of the core's control task body
// (runtime/control_task.h); between wakes the task blocks, so core 1's idle task runs and the
// task watchdog is fed.
#include <algorithm>

#include "driver/gpio.h"
#include "driver/gptimer.h"
#include "drone.h"
#include "esp_attr.h"
#include "esp_intr_alloc.h"
#include "esp_log.h"
#include "esp_task_wdt.h"
#include "esp_timer.h"
#include "freertos/FreeRTOS.h"
#include "freertos/task.h"

namespace swiftlet::firmware {

namespace {
constexpr const char* kTag = "control";
// After this many ticks in a row that found the next wake-up already pending (overruns), the
// task sleeps one RTOS tick so the idle task and the watchdog still run; the loop statistics
// (jitter, overruns) show it in telemetry.
constexpr int kMaxBackToBack = 50;

TaskHandle_t g_control_task = nullptr;

bool IRAM_ATTR on_alarm(gptimer_handle_t, const gptimer_alarm_event_data_t*, void* task) {
  BaseType_t woken = pdFALSE;
  vTaskNotifyGiveFromISR(static_cast<TaskHandle_t>(task), &woken);
  return woken == pdTRUE;
}

// The IMU's INT edge: the sample's time (esp_timer_get_time is in IRAM: esp_timer's
// IRAM_ATTR in 5.4 and 5.5, ESP_TIMER_IN_IRAM in 6.0) and, while data-ready wakes the loop, the
// wake-up. 32-bit stores only: lock-free on the S3, where a 64-bit one is not.
void IRAM_ATTR on_data_ready(void* arg) {
  Drone& d = *static_cast<Drone*>(arg);
  d.data_ready_us.store(static_cast<std::uint32_t>(esp_timer_get_time()),
                        std::memory_order_relaxed);
  d.data_ready_edges.store(d.data_ready_edges.load(std::memory_order_relaxed) + 1,
                           std::memory_order_release);
  if (!d.wake_on_data_ready.load(std::memory_order_relaxed)) return;
  BaseType_t woken = pdFALSE;
  vTaskNotifyGiveFromISR(g_control_task, &woken);
  portYIELD_FROM_ISR(woken);
}

gptimer_handle_t make_timer(float rate_hz) {
  gptimer_handle_t timer = nullptr;
  gptimer_config_t tc{};
  tc.clk_src = GPTIMER_CLK_SRC_DEFAULT;
  tc.direction = GPTIMER_COUNT_UP;
  tc.resolution_hz = 1'000'000;
  ESP_ERROR_CHECK(gptimer_new_timer(&tc, &timer));
  gptimer_event_callbacks_t callbacks{};
  callbacks.on_alarm = on_alarm;
  ESP_ERROR_CHECK(gptimer_register_event_callbacks(timer, &callbacks, g_control_task));
  gptimer_alarm_config_t alarm{};
  alarm.alarm_count = static_cast<std::uint64_t>(1e6f / rate_hz);
  alarm.reload_count = 0;
  alarm.flags.auto_reload_on_alarm = true;
  ESP_ERROR_CHECK(gptimer_set_alarm_action(timer, &alarm));
  ESP_ERROR_CHECK(gptimer_enable(timer));
  return timer;
}

// The INT pin: input, rising edge (INT_PIN_CFG: active high, push-pull, 50 us pulse), its ISR on
// this core and runnable with the cache off (ESP_INTR_FLAG_IRAM).
bool attach_data_ready(Drone& d) {
  gpio_config_t io{};
  io.pin_bit_mask = 1ull << d.board.imu_int;
  io.mode = GPIO_MODE_INPUT;
  io.pull_up_en = GPIO_PULLUP_DISABLE;
  io.pull_down_en = GPIO_PULLDOWN_ENABLE;  // a loose wire reads low: no edges, the fall-back
  io.intr_type = GPIO_INTR_POSEDGE;
  if (gpio_config(&io) != ESP_OK) return false;
  const esp_err_t e = gpio_install_isr_service(ESP_INTR_FLAG_IRAM);
  if (e != ESP_OK && e != ESP_ERR_INVALID_STATE) return false;  // INVALID_STATE: installed already
  return gpio_isr_handler_add(static_cast<gpio_num_t>(d.board.imu_int), on_data_ready, &d) ==
         ESP_OK;
}
}  // namespace

void control_task(void* arg) {
  Drone& d = *static_cast<Drone*>(arg);
  g_control_task = xTaskGetCurrentTaskHandle();
  const float rate_hz = d.control.rate_hz();  // started in boot(), before the comms task runs
  gptimer_handle_t timer = make_timer(rate_hz);
  if (d.control.wake_source() == WakeSource::kDataReady) {
    if (attach_data_ready(d)) {
      d.wake_on_data_ready.store(true);
    } else {
      ESP_LOGE(kTag, "INT GPIO %d would not take an interrupt: the loop runs on its timer",
               d.board.imu_int);
      while (!d.control.on_wait(false)) {
      }
    }
  }
  ESP_ERROR_CHECK(esp_task_wdt_add(nullptr));
  if (d.control.wake_source() == WakeSource::kTimer) ESP_ERROR_CHECK(gptimer_start(timer));
  ESP_LOGI(kTag, "%.0f Hz on core %d, woken by the %s", static_cast<double>(rate_hz),
           xPortGetCoreID(), to_string(d.control.wake_source()));

  std::uint32_t edges_seen = d.data_ready_edges.load();
  int back_to_back = 0;
  for (;;) {
    // Data-ready: a miss after two periods (at least two RTOS ticks). Timer: 100 ms without a
    // wake-up means the timer stopped; the motors then hold their last command only until the
    // watchdog resets the chip.
    const TickType_t wait =
        std::max<TickType_t>(2, pdMS_TO_TICKS(d.control.wait_timeout_us() / 1000));
    const std::uint32_t pending = ulTaskNotifyTake(pdTRUE, wait);
    if (d.control.on_wait(pending > 0)) {
      d.wake_on_data_ready.store(false);
      ESP_ERROR_CHECK(gptimer_start(timer));
      ESP_LOGW(kTag, "IMU data-ready stopped: the loop runs on its timer");
    }
    if (pending == 0) continue;
    // The sample's own time when an edge came since the last step (also on the timer, with the
    // pin wired: the loop statistics then show the beat between the two clocks).
    const std::uint32_t edges = d.data_ready_edges.load(std::memory_order_acquire);
    if (edges != edges_seen) {
      edges_seen = edges;
      const std::uint64_t t =
          widen_us(d.clock.now_us(), d.data_ready_us.load(std::memory_order_relaxed));
      if (d.board.imu_chip == ImuChip::kIcm42688)
        d.icm.stamp_next_read(t);
      else
        d.mpu.stamp_next_read(t);
    }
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
