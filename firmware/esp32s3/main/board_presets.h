// The board presets: the camera's pins (fixed by each board's wiring) and the suggested pins for
// the IMU, motors, battery and LED. Plain data, no ESP-IDF: the host test
// (firmware/tests/board_presets_test.cpp) checks that no preset uses a pin twice, that every pin
// is a GPIO the S3 module leaves free (not flash / octal PSRAM), that the battery is on ADC1
// (ADC2 is taken by Wi-Fi), and that Kconfig.projbuild's defaults are these.
//
// Sources of the camera pinouts:
// - Seeed Studio, "Getting Started with Seeed Studio XIAO ESP32S3 (Sense)", pin definition of
//   the camera connector (wiki.seeedstudio.com/XIAO_ESP32S3_Sense_Getting_Started).
// - Espressif ESP32-S3-EYE schematic / esp32-camera's ESP32S3_EYE pin map; the Freenove
//   ESP32-S3-WROOM CAM board uses the same camera wiring.
#pragma once

#include <array>
#include <cstdint>

namespace swiftlet::firmware {

struct CameraPins {
  int pwdn, reset, xclk, sccb_sda, sccb_scl;
  std::array<int, 8> data;  // D0 (Y2) .. D7 (Y9)
  int vsync, href, pclk;
};

struct BoardPreset {
  const char* name;
  const char* kconfig;  // the Kconfig choice that selects it
  CameraPins camera;
  int imu_sda, imu_scl;
  std::array<int, 4> motors;  // mixer order: front right, rear right, rear left, front left
  int battery_adc;            // -1: none
  int led;                    // -1: none
  bool led_active_low;
};

inline constexpr BoardPreset kXiaoEsp32s3Sense{
    "Seeed Studio XIAO ESP32S3 Sense",
    "SWIFTLET_BOARD_XIAO_ESP32S3_SENSE",
    {-1, -1, 10, 40, 39, {15, 17, 18, 16, 14, 12, 11, 48}, 38, 47, 13},
    5,
    6,             // D4 / D5, the board's I2C pins
    {1, 2, 3, 4},  // D0-D3
    7,             // D8: ADC1 channel 6, through a divider
    21,
    true,  // the user LED, lit when low
};

inline constexpr BoardPreset kEsp32s3Eye{
    "ESP32-S3-EYE pinout (Freenove ESP32-S3-WROOM CAM)",
    "SWIFTLET_BOARD_ESP32S3_EYE",
    {-1, -1, 15, 4, 5, {11, 9, 8, 10, 12, 18, 17, 16}, 6, 7, 13},
    41,
    42,
    {14, 21, 47, 48},
    1,  // ADC1 channel 0
    2,
    false,
};

inline constexpr std::array<const BoardPreset*, 2> kBoardPresets{&kXiaoEsp32s3Sense, &kEsp32s3Eye};

// GPIOs the S3 modules of these boards do not leave to the application: 26-32 (SPI flash and
// PSRAM) and 33-37 (octal PSRAM on the N8R8 modules), and 19/20 (USB, the console) [ESP32-S3
// datasheet, section 2.3 "Pin Overview", and its notes on the octal-PSRAM modules].
constexpr bool gpio_usable(int gpio) {
  return gpio >= 0 && gpio <= 48 && !(gpio >= 19 && gpio <= 20) && !(gpio >= 26 && gpio <= 37) &&
         gpio != 22 && gpio != 23 && gpio != 24 && gpio != 25;  // 22-25 do not exist on the S3
}
// ADC1 is GPIO 1-10 on the S3 (channels 0-9); ADC2 cannot be read while Wi-Fi runs.
constexpr bool gpio_on_adc1(int gpio) { return gpio >= 1 && gpio <= 10; }

}  // namespace swiftlet::firmware
