// Boot: storage and key, the board's drivers, Wi-Fi, then the tasks. Motors are driven to
// "stopped" before anything else can run, and stay there until the flight core arms (which it
// refuses, with a reason in telemetry, until the link, IMU, attitude estimate and throttle
// allow it). A missing camera means no video, said in the log and in `status`; a missing or
// failed IMU means the drone never arms (arming refusal "IMU unhealthy", LED "fault").
#include <new>

#include "drone.h"
#include "esp_log.h"
#include "esp_random.h"
#include "freertos/FreeRTOS.h"
#include "freertos/task.h"
#include "swiftlet/math/angle.h"
#include "wifi.h"

namespace swiftlet::firmware {
namespace {

constexpr const char* kTag = "swiftlet";
constexpr int kCalibrationAttempts = 10;

// The Drone lives in static storage, built in place once the board and key are known.
alignas(Drone) std::uint8_t drone_storage[sizeof(Drone)];

void print_key(const link::PairingKey& key) {
  char hex[65];
  link::key_to_hex(key, hex);
  ESP_LOGW(kTag, "new link key: %s", hex);
  ESP_LOGW(kTag,
           "put it in ~/.config/swiftlet/link.key on the ground station (mode 0600), or send the "
           "ground station's key here with `swiftlet pair` (docs/firmware.md)");
}

// Initialises the chosen IMU, then calibrates its gyro at rest (retrying while it is moved).
template <typename Chip>
void init_and_calibrate(Drone& d, Chip& chip, const char* name) {
  const ImuStatus s = chip.init();
  if (s != ImuStatus::kOk) {
    ESP_LOGE(kTag, "%s: %s (WHO_AM_I 0x%02x)", name, to_string(s), chip.identity());
    return;
  }
  for (int attempt = 1; attempt <= kCalibrationAttempts; ++attempt) {
    const ImuStatus c = chip.calibrate_gyro();
    if (c == ImuStatus::kOk) {
      const Vec3& b = chip.gyro_bias();
      ESP_LOGI(kTag, "%s ready, gyro bias %.2f %.2f %.2f deg/s", name,
               static_cast<double>(rad_to_deg(b.x)), static_cast<double>(rad_to_deg(b.y)),
               static_cast<double>(rad_to_deg(b.z)));
      d.imu_ok = true;
      return;
    }
    ESP_LOGW(kTag, "gyro calibration: %s; keep the drone still (attempt %d of %d)", to_string(c),
             attempt, kCalibrationAttempts);
    vTaskDelay(pdMS_TO_TICKS(1000));
  }
}

// Data-ready wakes the loop only with the INT pin wired and the chip able to sample at the
// control rate itself (sample_at_control_rate, per chip); otherwise the timer, and the log says
// why.
template <typename Chip>
void choose_data_ready(Drone& d, Chip& chip, const char* name, const char* rates) {
  if (d.board.imu_int < 0) return;
  const float rate = d.controller.parameters().get(ParamId::kCtlRateHz);
  auto s = chip.settings();
  d.data_ready = sample_at_control_rate(s, rate);
  if (!d.data_ready) {
    ESP_LOGW(kTag,
             "%s cannot sample at ctl.rate_hz %.0f (its rates: %s): the loop runs on its timer",
             name, static_cast<double>(rate), rates);
    return;
  }
  chip.reconfigure(s);
  ESP_LOGI(kTag, "%s data-ready on GPIO %d at %.0f Hz", name, d.board.imu_int,
           static_cast<double>(rate));
}

void start_imu(Drone& d) {
  const BoardConfig& b = d.board;
  if (b.imu_chip == ImuChip::kIcm42688) {
    if (b.spi_sclk < 0 || b.spi_mosi < 0 || b.spi_miso < 0 || b.spi_cs < 0) {
      ESP_LOGE(kTag,
               "ICM-42688-P chosen but its SPI pins are not set (menuconfig: Swiftlet > IMU)");
      return;
    }
    if (d.spi.open(b.spi_sclk, b.spi_mosi, b.spi_miso, b.spi_cs) != ESP_OK) {
      ESP_LOGE(kTag, "SPI bus would not open");
      return;
    }
    choose_data_ready(d, d.icm, "ICM-42688-P", "500 Hz, 1, 2, 4 kHz ...");
    init_and_calibrate(d, d.icm, "ICM-42688-P");
    return;
  }
  choose_data_ready(d, d.mpu, "MPU-6050", "1 kHz / n, or 8 kHz / n with the 256 Hz low-pass");
  if (d.i2c.open(b.imu_sda, b.imu_scl, b.imu_address, b.imu_i2c_hz) != ESP_OK) {
    ESP_LOGE(kTag, "I2C bus on SDA %d / SCL %d would not open", b.imu_sda, b.imu_scl);
    return;
  }
  init_and_calibrate(d, d.mpu, "MPU-6050");
}

// The stored table over the defaults. For ctl.rate_hz, Kconfig (CONFIG_SWIFTLET_CONTROL_RATE_HZ)
// is the default and a stored value wins: a rate set from the ground survives a reboot, and the
// log says which one this start flies.
void load_parameters(Drone& d) {
  ParameterTable& p = d.controller.parameters();
  p.set(ParamId::kCtlRateHz, d.board.control_rate_hz);
  const int restored = d.nvs.load_parameters(p);
  ESP_LOGI(kTag, "%d parameters restored from NVS", restored);
  const float rate = p.get(ParamId::kCtlRateHz);
  if (rate != d.board.control_rate_hz) {
    ESP_LOGW(kTag, "ctl.rate_hz %.0f Hz: the stored value wins over Kconfig's %.0f Hz",
             static_cast<double>(rate), static_cast<double>(d.board.control_rate_hz));
  } else {
    ESP_LOGI(kTag, "ctl.rate_hz %.0f Hz (Kconfig, no other value stored)",
             static_cast<double>(rate));
  }
}

void boot() {
  const BoardConfig board = board_config();
  ESP_LOGI(kTag, "Swiftlet on %s, %s motors", board.preset->name, to_string(board.motor_output));

  NvsStore nvs;
  const bool storage = nvs.open();
  if (!storage) ESP_LOGE(kTag, "NVS would not open: key and parameters will not persist");
  link::PairingKey key{};
  if (!nvs.load_key(key)) {
    esp_fill_random(key.data(), key.size());  // the RF-noise RNG: true random once Wi-Fi runs;
    nvs.save_key(key);                        // before that, seeded from the SAR ADC noise
    print_key(key);
  }
  link::DroneLinkSettings ls;
  ls.counter_start = static_cast<std::uint64_t>(nvs.next_boot_count()) << 40;  // drone_link.h
  do {
    ls.session = esp_random();  // this boot's session: commands recorded before it are refused
  } while (ls.session == 0);
  Mpu6050Settings mpu;
  mpu.remap = board.imu_mount;
  Icm42688Settings icm;
  icm.remap = board.imu_mount;
  Drone& d = *new (drone_storage) Drone(board, mpu, icm, key, ls);
  d.nvs = nvs;

  const esp_err_t motors = d.motors.open(board);  // outputs at "stopped" from here on
  if (motors != ESP_OK)
    ESP_LOGE(kTag, "motor outputs would not open (%s): check the motor pins",
             esp_err_to_name(motors));
  d.motors.write(MotorOutputs::stopped());
  load_parameters(d);

  d.led.open(board.led, board.led_active_low);
  d.battery_ok = d.battery.open(board.battery_adc);
  if (!d.battery_ok)
    ESP_LOGW(kTag, "no battery measurement (GPIO %d is not an ADC1 pin, or none set)",
             board.battery_adc);
  start_imu(d);
  if (!start_wifi(d.mac)) ESP_LOGE(kTag, "Wi-Fi did not start");
  if (!d.udp.open(14650)) ESP_LOGE(kTag, "UDP port 14650 would not open");
  if (board.camera) d.camera_ok = d.camera.open(board.preset->camera);
  if (!d.camera_ok) ESP_LOGW(kTag, "no camera: the drone flies without video");

  // The run starts with the table as it is now: ctl.rate_hz and the other boot-only
  // parameters are fixed until the next start.
  d.control.start(d.data_ready && d.imu_ok ? WakeSource::kDataReady : WakeSource::kTimer);
  CommsTaskSettings cs;
  cs.battery.divider = board.battery_divider;
  cs.imu_ok = d.imu_ok;
  cs.camera_name = d.camera_ok ? d.camera.sensor_name() : "none";
  d.comms.emplace(CommsTaskPorts{d.link, d.parameter_service, d.camera_ok ? &d.streamer : nullptr,
                                 d.battery_ok ? &d.battery : nullptr, nullptr, d.led, d.nvs,
                                 d.system, d.console},
                  cs);

  // Core 1: control, above everything else the application runs. Core 0: Wi-Fi (pinned there by
  // sdkconfig), comms, camera capture, console.
  xTaskCreatePinnedToCore(control_task, "control", 6144, &d, configMAX_PRIORITIES - 2, nullptr, 1);
  xTaskCreatePinnedToCore(comms_task, "comms", 8192, &d, 5, nullptr, 0);
  xTaskCreatePinnedToCore(console_task, "console", 3072, &d, 2, nullptr, 0);
}

}  // namespace
}  // namespace swiftlet::firmware

extern "C" void app_main(void) { swiftlet::firmware::boot(); }
