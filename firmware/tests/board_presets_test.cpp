// The firmware's board presets on the host: every preset's pins are distinct, usable on the S3
// module (not flash / octal PSRAM / USB), the battery is on ADC1, the camera matches the
// published pinouts, and Kconfig.projbuild's defaults are the presets' pins.
#include "board_presets.h"

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace swiftlet::firmware {
namespace {

std::vector<int> all_pins(const BoardPreset& b) {
  std::vector<int> pins = {
      b.camera.xclk, b.camera.sccb_sda, b.camera.sccb_scl, b.camera.vsync, b.camera.href,
      b.camera.pclk, b.imu_sda,         b.imu_scl,         b.battery_adc,  b.led};
  pins.insert(pins.end(), b.camera.data.begin(), b.camera.data.end());
  pins.insert(pins.end(), b.motors.begin(), b.motors.end());
  for (int p : {b.camera.pwdn, b.camera.reset}) {
    if (p >= 0) pins.push_back(p);
  }
  return pins;
}

TEST(BoardPresets, PinsAreDistinctAndUsable) {
  for (const BoardPreset* b : kBoardPresets) {
    std::set<int> seen;
    for (int p : all_pins(*b)) {
      EXPECT_TRUE(gpio_usable(p)) << b->name << ": GPIO " << p;
      EXPECT_TRUE(seen.insert(p).second) << b->name << ": GPIO " << p << " used twice";
    }
    EXPECT_TRUE(gpio_on_adc1(b->battery_adc)) << b->name;
  }
}

TEST(BoardPresets, CameraPinsAreThePublishedOnes) {
  // XIAO ESP32S3 Sense (Seeed wiki): XCLK 10, SIOD 40, SIOC 39, Y2..Y9 15 17 18 16 14 12 11 48,
  // VSYNC 38, HREF 47, PCLK 13.
  const CameraPins& x = kXiaoEsp32s3Sense.camera;
  EXPECT_EQ(x.xclk, 10);
  EXPECT_EQ(x.data, (std::array<int, 8>{15, 17, 18, 16, 14, 12, 11, 48}));
  EXPECT_EQ(x.pclk, 13);
  // ESP32-S3-EYE: XCLK 15, SIOD 4, SIOC 5, Y2..Y9 11 9 8 10 12 18 17 16, VSYNC 6, HREF 7, PCLK 13.
  const CameraPins& e = kEsp32s3Eye.camera;
  EXPECT_EQ(e.xclk, 15);
  EXPECT_EQ(e.data, (std::array<int, 8>{11, 9, 8, 10, 12, 18, 17, 16}));
  EXPECT_EQ(e.vsync, 6);
}

// The `default N if <board>` lines of one Kconfig symbol.
int kconfig_default(const std::string& kconfig, const std::string& symbol,
                    const std::string& board) {
  const std::size_t at = kconfig.find("config " + symbol + "\n");
  if (at == std::string::npos) return -1000;
  const std::size_t end = kconfig.find("config ", at + 7);
  const std::string block = kconfig.substr(at, end - at);
  const std::regex line("default (-?[0-9]+) if " + board);
  std::smatch m;
  return std::regex_search(block, m, line) ? std::stoi(m[1]) : -1000;
}

TEST(BoardPresets, KconfigDefaultsMatch) {
  std::ifstream in(SWIFTLET_KCONFIG);
  ASSERT_TRUE(in) << SWIFTLET_KCONFIG;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string k = ss.str();
  for (const BoardPreset* b : kBoardPresets) {
    const std::string board = b->kconfig;
    EXPECT_EQ(kconfig_default(k, "SWIFTLET_IMU_SDA", board), b->imu_sda) << board;
    EXPECT_EQ(kconfig_default(k, "SWIFTLET_IMU_SCL", board), b->imu_scl) << board;
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(kconfig_default(k, "SWIFTLET_MOTOR" + std::to_string(i + 1) + "_GPIO", board),
                b->motors[i])
          << board;
    }
    EXPECT_EQ(kconfig_default(k, "SWIFTLET_BATTERY_GPIO", board), b->battery_adc) << board;
    EXPECT_EQ(kconfig_default(k, "SWIFTLET_LED_GPIO", board), b->led) << board;
    EXPECT_NE(k.find("config " + board + "\n"), std::string::npos) << board;
  }
}

}  // namespace
}  // namespace swiftlet::firmware
