// The comms task on core 0: every millisecond it runs the link (commands in, telemetry out at
// 50 Hz, parameter requests and replies), sends video chunks (a bounded number per poll), reads
// the battery at 10 Hz, shows the state on the LED, stores changed parameters in NVS once the
// drone is disarmed and they have been still for 3 s, and acts on console lines.
#include <cinttypes>
#include <cmath>

#include "drone.h"
#include "esp_log.h"
#include "esp_system.h"
#include "freertos/FreeRTOS.h"
#include "freertos/task.h"

namespace swiftlet::firmware {

namespace {
constexpr const char* kTag = "comms";
constexpr std::uint64_t kBatteryPeriodUs = 100'000;
constexpr std::uint64_t kSaveAfterUs = 3'000'000;

void print_status(const Drone& d) {
  const FlightTelemetry& t = d.link.latest_telemetry();
  ESP_LOGI(kTag, "%s (arming: %s), loop %.1f Hz, jitter p99 %" PRIu32 " us, overruns %" PRIu32 ", IMU %s, camera %s, "
           "battery %.2f V (%d cells), link received %" PRIu32 " rejected %" PRIu32 ", video frames sent %" PRIu32,
           to_string(t.state), to_string(t.arm_refusal), static_cast<double>(t.loop.rate_hz), t.loop.jitter_p99_us,
           t.loop.overruns, d.imu_ok ? "ok" : "FAILED", d.camera_ok ? d.camera.sensor_name() : "none",
           static_cast<double>(d.battery_monitor.volts()), d.battery_monitor.cells(), d.link.stats().received,
           d.link.stats().rejected, d.streamer.stats().frames_sent);
}

void handle_console(Drone& d, const link::ConsoleLine& line) {
  switch (line.command) {
    case link::ConsoleCommand::kKey:
      if (d.link.latest_telemetry().state != FlightState::kDisarmed) {
        ESP_LOGW(kTag, "key refused: disarm first");
        return;
      }
      if (d.nvs.save_key(line.key)) {
        ESP_LOGI(kTag, "link key stored; rebooting");
        vTaskDelay(pdMS_TO_TICKS(100));
        esp_restart();
      }
      ESP_LOGE(kTag, "could not store the key");
      return;
    case link::ConsoleCommand::kStatus: print_status(d); return;
    case link::ConsoleCommand::kReboot:
      if (d.link.latest_telemetry().state == FlightState::kDisarmed) esp_restart();
      ESP_LOGW(kTag, "reboot refused: disarm first");
      return;
    case link::ConsoleCommand::kMalformed: ESP_LOGW(kTag, "usage: key <64 hex digits>"); return;
    case link::ConsoleCommand::kUnknown: ESP_LOGW(kTag, "commands: key <64 hex digits> | status | reboot"); return;
    case link::ConsoleCommand::kNone: return;
  }
}
}  // namespace

void comms_task(void* arg) {
  Drone& d = *static_cast<Drone*>(arg);
  std::uint64_t next_battery = 0, changed_at = 0;
  bool unsaved = false;
  ParameterTable to_save;
  for (;;) {
    const std::uint64_t now = d.clock.now_us();
    if (d.battery_ok && now >= next_battery) {
      float mv = 0.0f;
      if (d.battery.read_mv(mv)) d.battery_monitor.update(mv, static_cast<float>(kBatteryPeriodUs) * 1e-6f);
      next_battery = now + kBatteryPeriodUs;
    }
    link::PortReadings port;
    port.battery_v = d.battery_monitor.volts();
    port.height_m = NAN;  // no height sensor on these builds
    d.link.poll(now, port);
    if (d.camera_ok) {
      const hal::Endpoint viewer = d.link.video_destination();
      if (viewer.valid()) d.streamer.set_destination({viewer.ipv4, video::kDefaultVideoPort});
      d.streamer.poll(static_cast<std::uint32_t>(now));
      char text[link::kMaxStatusText + 1];
      if (d.streamer.take_rate_notice(text)) {
        d.link.announce(d.streamer.camera_rate().slow() ? 4 : 6, text, now);
        ESP_LOGW(kTag, "%s", text);
      }
    }
    const FlightTelemetry& t = d.link.latest_telemetry();
    d.led.show(status_pattern(t, d.imu_ok, d.battery_monitor.low()), static_cast<std::uint32_t>(now / 1000));
    if (d.parameters_to_save.read(to_save)) {
      unsaved = true;
      changed_at = now;
    }
    if (unsaved && t.state == FlightState::kDisarmed && now - changed_at > kSaveAfterUs) {
      // NVS writes stall the flash cache; the control path is IRAM-safe for its timer only,
      // so they wait until the drone is disarmed.
      unsaved = !d.nvs.save_parameters(to_save);
      ESP_LOGI(kTag, "parameters %s", unsaved ? "NOT saved" : "saved");
    }
    link::ConsoleLine line;
    while (d.console.pop(line)) handle_console(d, line);
    vTaskDelay(1);
  }
}

}  // namespace swiftlet::firmware
