// The MPU-6050 driver: identity check, reset, clock, digital low-pass, ranges and sample rate
// (read back to verify), burst reads scaled to SI units and remapped to the body frame, and a
// gyro calibration that refuses to run unless the vehicle is at rest. Speaks only
// hal::RegisterBus, so the whole register sequence is tested against a register-level fake of
// the chip (core/testing/swiftlet/testing/fake_mpu6050.h). Register map: mpu6050_registers.h.
#pragma once

#include <cstdint>

#include "swiftlet/drivers/axis_remap.h"
#include "swiftlet/drivers/inertial_sample.h"
#include "swiftlet/drivers/register_imu.h"

namespace swiftlet {

// Full-scale ranges [RM 4.4, 4.5] and digital low-pass settings [RM 4.3], as register values.
enum class GyroRange : std::uint8_t { k250dps = 0, k500dps = 1, k1000dps = 2, k2000dps = 3 };
enum class AccelRange : std::uint8_t { k2g = 0, k4g = 1, k8g = 2, k16g = 3 };
enum class GyroLowPass : std::uint8_t {
  k256Hz = 0,
  k188Hz = 1,
  k98Hz = 2,
  k42Hz = 3,
  k20Hz = 4,
  k10Hz = 5,
  k5Hz = 6
};

float gyro_lsb_per_dps(GyroRange r);  // 131, 65.5, 32.8, 16.4 [PS 6.1]
float accel_lsb_per_g(AccelRange r);  // 16384, 8192, 4096, 2048 [PS 6.2]
// SMPLRT_DIV for `rate_hz`: the gyro outputs at 8 kHz with the low-pass off (256 Hz setting)
// and at 1 kHz otherwise [RM 4.2]. The rate actually obtained is returned in `actual_hz`.
std::uint8_t sample_rate_divider(GyroLowPass lp, float rate_hz, float& actual_hz);

// The 14-byte burst from ACCEL_XOUT_H: big-endian words [RM 4.17-4.19].
RawInertial parse_mpu6050_burst(const std::uint8_t bytes[14]);

struct Mpu6050Settings : RegisterImuSettings {
  GyroRange gyro_range = GyroRange::k2000dps;  // a crash or flip exceeds 1000 deg/s
  AccelRange accel_range = AccelRange::k8g;    // motor vibration on a micro quad reaches 4 g
  GyroLowPass low_pass = GyroLowPass::k98Hz;   // well above the 400 Hz loop's control bandwidth,
                                               // well below its 200 Hz Nyquist limit
  float sample_rate_hz = 1000.0f;
  // Calibration at rest (RegisterImuSettings): refused when any axis varies more than 0.5 deg/s
  // (MPU-6050 noise at 98 Hz is ~0.05 deg/s rms [PS 6.1]: 0.005 deg/s/sqrt(Hz)) or the bias
  // exceeds its ±20 deg/s specification.
};

// For a loop woken by data-ready the chip must sample at the control rate itself: with the set
// low-pass when 1 kHz / n gives the rate, else with the low-pass at 256 Hz, whose 8 kHz gyro rate
// / n does (400 Hz: 8 kHz / 20), else not at all. Within
// 0.5 %. Sets s.low_pass and s.sample_rate_hz and returns true, or leaves s and returns false
// (the loop stays on its timer).
bool sample_at_control_rate(Mpu6050Settings& s, float rate_hz);

class Mpu6050 final : public RegisterImu {
 public:
  Mpu6050(hal::RegisterBus& bus, const hal::Clock& clock, const Mpu6050Settings& settings = {});

  // New settings for the next init() (the sample rate and low-pass chosen once the control
  // rate is known: sample_at_control_rate).
  void reconfigure(const Mpu6050Settings& settings) { s_ = settings; }
  const Mpu6050Settings& settings() const { return s_; }
  // Identity, reset, wake on the PLL clock, configure, verify. Blocks ~200 ms (delays on the bus).
  ImuStatus init();
  float sample_rate_hz() const { return actual_rate_hz_; }

 private:
  bool read_burst(RawInertial& raw, float& temperature_c) override;

  Mpu6050Settings s_;
  float actual_rate_hz_ = 0.0f;
};

}  // namespace swiftlet
