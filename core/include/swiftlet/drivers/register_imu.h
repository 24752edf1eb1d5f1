// RegisterImu: the part of an IMU driver that does not depend on the chip — the hal::Imu read
// (one burst, scaled, remapped, bias removed, stamped), the gyro calibration at rest, and the
// counters. A chip driver (mpu6050.h, icm42688.h) adds its start-up sequence and says how to
// read one burst and what its scales are.
#pragma once

#include "swiftlet/drivers/inertial_sample.h"
#include "swiftlet/hal/hal.h"
#include "swiftlet/hal/register_bus.h"

namespace swiftlet {

struct RegisterImuSettings {
  AxisRemap remap;
  int calibration_samples = 500;  // 1 ms apart
  RestLimits rest;
};

class RegisterImu : public hal::Imu {
 public:
  // Gyro bias from calibration_samples readings at rest. Blocks ~0.5 s.
  ImuStatus calibrate_gyro();
  void set_gyro_bias(const Vec3& bias_rad_s) { bias_rad_s_ = bias_rad_s; }

  // One burst: body-frame gyro (rad/s, bias removed) and specific force (m/s^2), stamped with
  // the clock. False and out.healthy = false on a bus error, before init succeeded, or when
  // the chip has no sample yet.
  bool read(ImuSample& out) final;
  // The next read() carries this measurement time (the data-ready interrupt's, on the clock)
  // and ImuSample::measured; without it a read is stamped with the time it was made.
  void stamp_next_read(std::uint64_t measured_us) {
    stamp_us_ = measured_us;
    stamped_ = true;
  }

  std::uint8_t identity() const { return identity_; }
  float temperature_c() const { return temperature_c_; }
  const Vec3& gyro_bias() const { return bias_rad_s_; }
  std::uint32_t read_errors() const { return read_errors_; }

 protected:
  RegisterImu(hal::RegisterBus& bus, const hal::Clock& clock, const RegisterImuSettings& s)
      : bus_(bus), clock_(clock), common_(s) {}
  ~RegisterImu() = default;

  // The chip's burst: fills raw (false: not read, or no data) and the temperature in deg C.
  virtual bool read_burst(RawInertial& raw, float& temperature_c) = 0;
  // Called by the chip's init once configured (scales from its ranges), or with ready = false.
  void set_ready(bool ready, float gyro_lsb_per_dps = 1.0f, float accel_lsb_per_g = 1.0f);

  hal::RegisterBus& bus_;
  std::uint8_t identity_ = 0;

 private:
  bool read_counted(RawInertial& raw);

  const hal::Clock& clock_;
  RegisterImuSettings common_;
  float gyro_lsb_per_dps_ = 1.0f;
  float gyro_scale_ = 0.0f;   // rad/s per LSB
  float accel_scale_ = 0.0f;  // m/s^2 per LSB
  float temperature_c_ = 0.0f;
  Vec3 bias_rad_s_;
  std::uint32_t read_errors_ = 0;
  bool ready_ = false;
  std::uint64_t stamp_us_ = 0;
  bool stamped_ = false;
};

}  // namespace swiftlet
