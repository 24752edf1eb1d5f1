// SyntheticImu: exact IMU readings for a prescribed motion (body rates integrated into the true
// attitude), with optional bias, noise, vibration and linear acceleration, for estimator tests
// whose ground truth is known exactly.
#pragma once

#include <cmath>
#include <random>

#include "swiftlet/hal/imu_sample.h"
#include "swiftlet/math/angle.h"
#include "swiftlet/math/quaternion.h"

namespace swiftlet::testing {

class SyntheticImu {
 public:
  explicit SyntheticImu(float rate_hz, unsigned seed = 1) : dt_(1.0f / rate_hz), rng_(seed) {}

  Quaternion truth;                    // body -> NED
  Vec3 field_ned{20.0f, 0.0f, 45.0f};  // uT, north and down (mid-latitude Europe)
  Vec3 gyro_bias;                      // rad/s
  float gyro_noise = 0.0f;             // rad/s, standard deviation per sample
  float accel_noise = 0.0f;            // m/s^2, standard deviation per sample
  float vibration_amplitude = 0.0f;    // m/s^2 on each axis, sinusoidal
  float vibration_hz = 120.0f;

  float dt() const { return dt_; }

  // Advances the truth by `rate` (body frame, rad/s) for one sample and returns the reading.
  // `linear_accel_ned` is the vehicle's acceleration (m/s^2), which the accelerometer adds.
  ImuSample step(const Vec3& rate, const Vec3& linear_accel_ned = {}) {
    const Vec3 half = rate * (0.5f * dt_);
    const float angle = norm(half);
    const Quaternion dq =
        angle > 0.0f ? from_axis_angle(half * (1.0f / angle), 2.0f * angle) : Quaternion{};
    truth = normalized(truth * dq);
    t_ += dt_;
    ImuSample s;
    s.timestamp_us = static_cast<std::uint64_t>(t_ * 1e6f);
    s.gyro_rad_s = rate + gyro_bias + noise(gyro_noise);
    const Vec3 specific_force_ned = linear_accel_ned - Vec3{0.0f, 0.0f, kGravity};
    const float vib = vibration_amplitude * std::sin(kTwoPi * vibration_hz * t_);
    s.accel_m_s2 = rotate_inverse(truth, specific_force_ned) + noise(accel_noise) +
                   Vec3{vib, -vib, 0.7f * vib};
    s.mag_ut = rotate_inverse(truth, field_ned);
    s.has_mag = true;
    s.healthy = true;
    return s;
  }

 private:
  Vec3 noise(float sigma) {
    if (sigma <= 0.0f) return {};
    std::normal_distribution<float> n(0.0f, sigma);
    return {n(rng_), n(rng_), n(rng_)};
  }

  float dt_;
  float t_ = 0.0f;
  std::mt19937 rng_;
};

// Inclination (tilt) error between two body -> NED attitudes, degrees: the angle between the
// vertical as each sees it in the body frame, independent of heading (BROAD's inclination).
inline float inclination_error_deg(const Quaternion& estimate, const Quaternion& truth) {
  const Vec3 a = rotate_inverse(estimate, {0.0f, 0.0f, 1.0f});
  const Vec3 b = rotate_inverse(truth, {0.0f, 0.0f, 1.0f});
  float c = dot(a, b);
  c = c > 1.0f ? 1.0f : (c < -1.0f ? -1.0f : c);
  return rad_to_deg(std::acos(c));
}

// Heading error, degrees in (-180, 180]: difference of the yaw angles of the body x axis.
inline float heading_error_deg(const Quaternion& estimate, const Quaternion& truth) {
  const Vec3 a = rotate(estimate, {1.0f, 0.0f, 0.0f});
  const Vec3 b = rotate(truth, {1.0f, 0.0f, 0.0f});
  return wrap_180(rad_to_deg(std::atan2(a.y, a.x) - std::atan2(b.y, b.x)));
}

}  // namespace swiftlet::testing
