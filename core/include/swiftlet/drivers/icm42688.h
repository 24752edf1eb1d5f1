// The ICM-42688-P driver (SPI on the S3, through hal::RegisterBus): identity, soft reset, both
// sensors in low-noise mode, ranges and 1 kHz output data rate (read back to verify), burst
// reads scaled and remapped, and the same gyro calibration at rest as the MPU-6050. A quieter,
// faster IMU for builders who want one; the register sequence is tested against a register-level
// fake (core/testing/swiftlet/testing/fake_icm42688.h).
#pragma once

#include "swiftlet/drivers/inertial_sample.h"
#include "swiftlet/drivers/register_imu.h"

namespace swiftlet {

// Full-scale ranges as register values (GYRO_CONFIG0, ACCEL_CONFIG0): the MPU-6050's order
// reversed.
enum class Icm42688GyroRange : std::uint8_t {
  k2000dps = 0,
  k1000dps = 1,
  k500dps = 2,
  k250dps = 3
};
enum class Icm42688AccelRange : std::uint8_t { k16g = 0, k8g = 1, k4g = 2, k2g = 3 };

float gyro_lsb_per_dps(Icm42688GyroRange r);  // 16.4, 32.8, 65.5, 131 [DS section 3, table 1]
float accel_lsb_per_g(Icm42688AccelRange r);  // 2048, 4096, 8192, 16384 [DS section 3, table 2]
RawInertial parse_icm42688_burst(const std::uint8_t bytes[14]);  // temperature first

struct Icm42688Settings : RegisterImuSettings {
  // Noise 2.8 mdps/sqrt(Hz) [DS section 3, table 1], quieter than the MPU-6050: a tighter rest
  // test.
  Icm42688Settings() { rest = {0.3f, 20.0f}; }
  Icm42688GyroRange gyro_range = Icm42688GyroRange::k2000dps;
  Icm42688AccelRange accel_range = Icm42688AccelRange::k8g;
  float sample_rate_hz = 1000.0f;  // one of the chip's output data rates (icm42688_registers.h)
};

// For a loop woken by data-ready the chip must sample at the control rate: true (and
// s.sample_rate_hz set) when the rate is one of its output data rates within 0.5 % -- 500 Hz,
// 1, 2, 4 kHz ... -- false, s untouched, otherwise (400 Hz is not one: the loop stays on its
// timer).
bool sample_at_control_rate(Icm42688Settings& s, float rate_hz);

class Icm42688 final : public RegisterImu {
 public:
  Icm42688(hal::RegisterBus& bus, const hal::Clock& clock, const Icm42688Settings& settings = {});

  // New settings for the next init() (the rate chosen once the control rate is known).
  void reconfigure(const Icm42688Settings& settings) { s_ = settings; }
  const Icm42688Settings& settings() const { return s_; }
  // Identity, soft reset, low-noise mode, ranges and rate, data-ready on INT1, verify. Blocks
  // ~50 ms.
  ImuStatus init();

 private:
  // False also while the chip reports "no data" (-32768) after a reset or brown-out.
  bool read_burst(RawInertial& raw, float& temperature_c) override;

  Icm42688Settings s_;
};

}  // namespace swiftlet
