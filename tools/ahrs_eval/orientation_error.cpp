#include "orientation_error.h"

#include <algorithm>
#include <cmath>

namespace swiftlet::ahrs {

namespace {
constexpr double kDeg = 180.0 / 3.14159265358979323846;

ReferenceQuaternion normalised(const ReferenceQuaternion& q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

ReferenceQuaternion multiply(const ReferenceQuaternion& a, const ReferenceQuaternion& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
}  // namespace

ErrorAngles orientation_error(const ReferenceQuaternion& estimate,
                              const ReferenceQuaternion& reference) {
  const ReferenceQuaternion r = normalised(reference);
  const ReferenceQuaternion e = multiply(normalised(estimate), {r.w, -r.x, -r.y, -r.z});
  const double w = std::min(1.0, std::fabs(e.w));
  ErrorAngles a;
  a.total_deg = 2.0 * std::acos(w) * kDeg;
  a.heading_deg = 2.0 * std::atan(std::fabs(e.z / e.w)) * kDeg;  // |w| = 0 gives 180 deg
  a.inclination_deg = 2.0 * std::acos(std::min(1.0, std::sqrt(e.w * e.w + e.z * e.z))) * kDeg;
  return a;
}

ReferenceQuaternion ned_to_enu(const Quaternion& body_to_ned) {
  // ENU <- NED: x_enu = y_ned, y_enu = x_ned, z_enu = -z_ned; 180 deg about (1, 1, 0)/sqrt 2.
  constexpr double h = 0.70710678118654752440;
  const Quaternion& q = body_to_ned;
  return multiply({0.0, h, h, 0.0}, {static_cast<double>(q.w), static_cast<double>(q.x),
                                     static_cast<double>(q.y), static_cast<double>(q.z)});
}

OrientationErrors evaluate(const BroadTrial& trial, AttitudeEstimator& estimator, bool use_mag) {
  estimator.reset();
  const float dt = static_cast<float>(1.0 / trial.sample_rate_hz);
  double total = 0.0, heading = 0.0, inclination = 0.0;
  OrientationErrors out;
  for (const BroadSample& s : trial.samples) {
    if (s.imu_valid) {
      ImuSample imu;
      imu.timestamp_us = static_cast<std::uint64_t>(s.t * 1e6);
      imu.gyro_rad_s = s.gyro;
      imu.accel_m_s2 = s.accel;
      imu.mag_ut = s.mag;
      imu.has_mag = use_mag;
      imu.healthy = true;
      estimator.update(imu, dt);
    }
    if (!s.movement || !s.reference_valid || !estimator.ready()) continue;
    const ErrorAngles e = orientation_error(ned_to_enu(estimator.attitude()), s.reference);
    total += e.total_deg * e.total_deg;
    heading += e.heading_deg * e.heading_deg;
    inclination += e.inclination_deg * e.inclination_deg;
    ++out.samples_scored;
  }
  if (out.samples_scored > 0) {
    const double n = static_cast<double>(out.samples_scored);
    out.total_rmse_deg = std::sqrt(total / n);
    out.heading_rmse_deg = std::sqrt(heading / n);
    out.inclination_rmse_deg = std::sqrt(inclination / n);
  }
  return out;
}

}  // namespace swiftlet::ahrs
