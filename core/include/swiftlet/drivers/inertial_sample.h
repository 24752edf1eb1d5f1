// What the IMU drivers share: a raw burst, its conversion to a body-frame ImuSample, and the
// statistics of a gyro calibration at rest. Each chip driver (mpu6050.h, icm42688.h) only knows
// its registers.
#pragma once

#include <cstdint>

#include "swiftlet/drivers/axis_remap.h"
#include "swiftlet/hal/imu_sample.h"

namespace swiftlet {

// Start-up and calibration results of the IMU drivers.
enum class ImuStatus : std::uint8_t {
  kOk = 0,
  kNoAnswer,        // the bus got no acknowledge
  kWrongIdentity,   // WHO_AM_I is not the expected chip's (a clone or another chip: identity())
  kConfigMismatch,  // a configuration register did not read back as written, or a bad mount
  kNotAtRest,       // calibration refused: the vehicle moved
  kBiasTooLarge,
  kNotInitialised,
};
const char* to_string(ImuStatus s);

struct RestLimits {
  float max_std_dps = 0.5f;
  float max_bias_dps = 20.0f;
};

struct RawInertial {
  std::int16_t accel[3] = {0, 0, 0};
  std::int16_t temperature = 0;
  std::int16_t gyro[3] = {0, 0, 0};
};

// Big-endian 16-bit word at b[i], b[i + 1] (both chips send their data that way).
inline std::int16_t big_endian_word(const std::uint8_t* b, int i) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>((b[i] << 8) | b[i + 1]));
}

// Scaled to rad/s and m/s^2, remapped to the body frame, gyro bias (body frame) removed. The
// chips' accelerometers read +1 g up their Z when flat (specific force), as ImuSample wants.
void to_body(const RawInertial& raw, float gyro_rad_per_lsb, float accel_m_s2_per_lsb,
             const AxisRemap& remap, const Vec3& gyro_bias_rad_s, ImuSample& out);

// Welford's running mean and variance per gyro axis, in deg/s (no sample buffer: no heap, small
// stack; stable in float over a few hundred samples).
class RestStatistics {
 public:
  void add(const std::int16_t gyro[3], float lsb_per_dps);
  int count() const { return n_; }
  float mean_dps(int axis) const { return mean_[axis]; }
  float std_dps(int axis) const;
  // kOk, kNotAtRest or kBiasTooLarge; on kOk `bias_rad_s` is the mean, remapped to the body.
  ImuStatus result(const RestLimits& limits, const AxisRemap& remap, Vec3& bias_rad_s) const;

 private:
  float mean_[3] = {0, 0, 0}, m2_[3] = {0, 0, 0};
  int n_ = 0;
};

}  // namespace swiftlet
