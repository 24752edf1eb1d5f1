#include "board.h"

#include "sdkconfig.h"

namespace swiftlet::firmware {

BoardConfig board_config() {
  BoardConfig b{};
#if CONFIG_SWIFTLET_BOARD_ESP32S3_EYE
  b.preset = &kEsp32s3Eye;
#else
  b.preset = &kXiaoEsp32s3Sense;
#endif
#if CONFIG_SWIFTLET_IMU_ICM42688
  b.imu_chip = ImuChip::kIcm42688;
  b.spi_sclk = CONFIG_SWIFTLET_IMU_SPI_SCLK;
  b.spi_mosi = CONFIG_SWIFTLET_IMU_SPI_MOSI;
  b.spi_miso = CONFIG_SWIFTLET_IMU_SPI_MISO;
  b.spi_cs = CONFIG_SWIFTLET_IMU_SPI_CS;
#else
  b.imu_chip = ImuChip::kMpu6050;
  b.spi_sclk = b.spi_mosi = b.spi_miso = b.spi_cs = -1;
#endif
  b.imu_sda = CONFIG_SWIFTLET_IMU_SDA;
  b.imu_scl = CONFIG_SWIFTLET_IMU_SCL;
  b.imu_i2c_hz = CONFIG_SWIFTLET_IMU_I2C_HZ;
  b.imu_int = CONFIG_SWIFTLET_IMU_INT_GPIO;
#if CONFIG_SWIFTLET_IMU_AD0_HIGH
  b.imu_address = 0x69;
#else
  b.imu_address = 0x68;
#endif
  // Chip axes to body axes (x forward, y right, z down); the chip's Z points up when flat.
#if CONFIG_SWIFTLET_IMU_MOUNT_FLAT_Y_FORWARD
  b.imu_mount = {{1, 0, 2}, {1, 1, -1}};
#elif CONFIG_SWIFTLET_IMU_MOUNT_FLAT_X_BACKWARD
  b.imu_mount = {{0, 1, 2}, {-1, 1, -1}};
#elif CONFIG_SWIFTLET_IMU_MOUNT_FLAT_Y_BACKWARD
  b.imu_mount = {{1, 0, 2}, {-1, -1, -1}};
#else
  b.imu_mount = {{0, 1, 2}, {1, -1, -1}};
#endif
#if CONFIG_SWIFTLET_MOTOR_DSHOT600
  b.motor_output = MotorOutput::kDshot600;
#elif CONFIG_SWIFTLET_MOTOR_DSHOT300
  b.motor_output = MotorOutput::kDshot300;
#elif CONFIG_SWIFTLET_MOTOR_ONESHOT125
  b.motor_output = MotorOutput::kOneShot125;
#elif CONFIG_SWIFTLET_MOTOR_ESC_PWM
  b.motor_output = MotorOutput::kEscPwm;
#else
  b.motor_output = MotorOutput::kBrushed;
#endif
#ifdef CONFIG_SWIFTLET_BRUSHED_PWM_HZ
  b.brushed_pwm_hz = CONFIG_SWIFTLET_BRUSHED_PWM_HZ;
#else
  b.brushed_pwm_hz = 20000;
#endif
  b.motors = {CONFIG_SWIFTLET_MOTOR1_GPIO, CONFIG_SWIFTLET_MOTOR2_GPIO, CONFIG_SWIFTLET_MOTOR3_GPIO,
              CONFIG_SWIFTLET_MOTOR4_GPIO};
  b.battery_adc = CONFIG_SWIFTLET_BATTERY_GPIO;
  b.battery_divider = static_cast<float>(CONFIG_SWIFTLET_BATTERY_DIVIDER_X1000) / 1000.0f;
  b.led = CONFIG_SWIFTLET_LED_GPIO;
#if CONFIG_SWIFTLET_LED_ACTIVE_LOW
  b.led_active_low = true;
#else
  b.led_active_low = false;
#endif
#if CONFIG_SWIFTLET_CAMERA
  b.camera = true;
#else
  b.camera = false;
#endif
  b.control_rate_hz = static_cast<float>(CONFIG_SWIFTLET_CONTROL_RATE_HZ);
  return b;
}

const char* to_string(MotorOutput m) {
  switch (m) {
    case MotorOutput::kBrushed:
      return "brushed PWM";
    case MotorOutput::kEscPwm:
      return "ESC PWM";
    case MotorOutput::kOneShot125:
      return "OneShot125";
    case MotorOutput::kDshot300:
      return "DShot300";
    case MotorOutput::kDshot600:
      return "DShot600";
  }
  return "?";
}

}  // namespace swiftlet::firmware
