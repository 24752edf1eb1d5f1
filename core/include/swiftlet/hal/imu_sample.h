// ImuSample: one inertial measurement in the body frame (x forward, y right, z down).
#pragma once

#include <cstdint>

#include "swiftlet/math/vec3.h"

namespace swiftlet {

struct ImuSample {
  // Monotonic time of the measurement when `measured` (the data-ready interrupt's time, or the
  // simulated IMU's sample instant); otherwise the time it was read.
  std::uint64_t timestamp_us = 0;
  bool measured = false;
  Vec3 gyro_rad_s;  // angular rate, rad/s
  // Specific force, m/s^2: what an accelerometer reads. Level and at rest it is (0, 0, -g):
  // the support pushes up (-z in FRD).
  Vec3 accel_m_s2;
  Vec3 mag_ut;  // magnetic field, microtesla (valid when has_mag)
  bool has_mag = false;
  bool healthy = false;  // the driver read the chip without error and in range
};

}  // namespace swiftlet
