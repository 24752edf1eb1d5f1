#include "swiftlet/drivers/inertial_sample.h"

#include <cmath>

#include "swiftlet/math/angle.h"

namespace swiftlet {

void to_body(const RawInertial& raw, float gyro_rad_per_lsb, float accel_m_s2_per_lsb,
             const AxisRemap& remap, const Vec3& gyro_bias_rad_s, ImuSample& out) {
  const Vec3 gyro{raw.gyro[0] * gyro_rad_per_lsb, raw.gyro[1] * gyro_rad_per_lsb,
                  raw.gyro[2] * gyro_rad_per_lsb};
  const Vec3 accel{raw.accel[0] * accel_m_s2_per_lsb, raw.accel[1] * accel_m_s2_per_lsb,
                   raw.accel[2] * accel_m_s2_per_lsb};
  out.gyro_rad_s = apply(remap, gyro) - gyro_bias_rad_s;
  out.accel_m_s2 = apply(remap, accel);
}

void RestStatistics::add(const std::int16_t gyro[3], float lsb_per_dps) {
  ++n_;
  for (int a = 0; a < 3; ++a) {
    const float x = static_cast<float>(gyro[a]) / lsb_per_dps;
    const float d = x - mean_[a];
    mean_[a] += d / static_cast<float>(n_);
    m2_[a] += d * (x - mean_[a]);
  }
}

const char* to_string(ImuStatus s) {
  switch (s) {
    case ImuStatus::kOk:
      return "ok";
    case ImuStatus::kNoAnswer:
      return "no answer on the bus (wiring, address, pull-ups)";
    case ImuStatus::kWrongIdentity:
      return "WHO_AM_I is not the chip's (another chip or a clone)";
    case ImuStatus::kConfigMismatch:
      return "configuration did not read back";
    case ImuStatus::kNotAtRest:
      return "moved during gyro calibration";
    case ImuStatus::kBiasTooLarge:
      return "gyro bias beyond its specification";
    case ImuStatus::kNotInitialised:
      return "not initialised";
  }
  return "?";
}

ImuStatus RestStatistics::result(const RestLimits& limits, const AxisRemap& remap,
                                 Vec3& bias_rad_s) const {
  for (int a = 0; a < 3; ++a) {
    if (std_dps(a) > limits.max_std_dps) return ImuStatus::kNotAtRest;
    if (std::fabs(mean_[a]) > limits.max_bias_dps) return ImuStatus::kBiasTooLarge;
  }
  bias_rad_s = apply(remap, Vec3{deg_to_rad(mean_[0]), deg_to_rad(mean_[1]), deg_to_rad(mean_[2])});
  return ImuStatus::kOk;
}

float RestStatistics::std_dps(int axis) const {
  return n_ > 1 ? std::sqrt(m2_[axis] / static_cast<float>(n_ - 1)) : 0.0f;
}

}  // namespace swiftlet
