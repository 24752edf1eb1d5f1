#include "swiftlet/drivers/register_imu.h"

#include "swiftlet/math/angle.h"

namespace swiftlet {

void RegisterImu::set_ready(bool ready, float gyro_lsb_per_dps, float accel_lsb_per_g) {
  ready_ = ready;
  gyro_lsb_per_dps_ = gyro_lsb_per_dps;
  gyro_scale_ = deg_to_rad(1.0f / gyro_lsb_per_dps);
  accel_scale_ = kGravity / accel_lsb_per_g;
}

bool RegisterImu::read_counted(RawInertial& raw) {
  if (read_burst(raw, temperature_c_)) return true;
  ++read_errors_;
  return false;
}

bool RegisterImu::read(ImuSample& out) {
  out.healthy = false;
  out.has_mag = false;
  RawInertial raw;
  const bool stamped = stamped_;
  stamped_ = false;
  if (!ready_ || !read_counted(raw)) return false;
  out.timestamp_us = stamped ? stamp_us_ : clock_.now_us();
  out.measured = stamped;
  to_body(raw, gyro_scale_, accel_scale_, common_.remap, bias_rad_s_, out);
  out.healthy = true;
  return true;
}

ImuStatus RegisterImu::calibrate_gyro() {
  if (!ready_) return ImuStatus::kNotInitialised;
  RestStatistics rest;
  for (int i = 0; i < common_.calibration_samples; ++i) {
    bus_.delay_ms(1);
    RawInertial raw;
    if (!read_counted(raw)) return ImuStatus::kNoAnswer;
    rest.add(raw.gyro, gyro_lsb_per_dps_);
  }
  Vec3 bias;
  const ImuStatus r = rest.result(common_.rest, common_.remap, bias);
  if (r == ImuStatus::kOk) bias_rad_s_ = bias;
  return r;
}

}  // namespace swiftlet
