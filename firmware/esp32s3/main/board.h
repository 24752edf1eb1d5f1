// The board this build flies: the preset chosen in menuconfig, with the pins menuconfig set.
// The only file that reads the Swiftlet Kconfig options for pins.
#pragma once

#include "board_presets.h"
#include "swiftlet/drivers/axis_remap.h"
#include "swiftlet/drivers/motor_protocol.h"

namespace swiftlet::firmware {

enum class MotorOutput { kBrushed, kEscPwm, kOneShot125, kDshot300, kDshot600 };
enum class ImuChip { kMpu6050, kIcm42688 };

struct BoardConfig {
  const BoardPreset* preset;
  ImuChip imu_chip;
  int imu_sda, imu_scl;
  int spi_sclk, spi_mosi, spi_miso, spi_cs;  // ICM-42688-P; -1 when not set
  unsigned imu_i2c_hz;
  std::uint8_t imu_address;
  AxisRemap imu_mount;
  int imu_int;  // data-ready GPIO; -1: not wired
  MotorOutput motor_output;
  unsigned brushed_pwm_hz;
  std::array<int, 4> motors;
  int battery_adc;
  float battery_divider;
  int led;
  bool led_active_low;
  bool camera;
  float control_rate_hz;
};

BoardConfig board_config();
const char* to_string(MotorOutput m);

}  // namespace swiftlet::firmware
