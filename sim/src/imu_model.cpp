#include "swiftlet/sim/imu_model.h"

#include <algorithm>
#include <cmath>

#include "swiftlet/math/angle.h"

namespace swiftlet::sim {

ImuModel::ImuModel(const ImuSpec& spec, float physics_dt, float sample_rate_hz, std::uint64_t seed)
    : spec_(spec), physics_dt_(physics_dt), rng_(seed, 0x1d5) {
  dlpf_alpha_ = spec.dlpf_hz > 0.0f ? 1.0f - std::exp(-kTwoPi * spec.dlpf_hz * physics_dt) : 1.0f;
  const float root_rate = std::sqrt(sample_rate_hz);
  gyro_sigma_ = spec.gyro_noise_density * root_rate;
  accel_sigma_ = spec.accel_noise_density * root_rate;
  const float root_dt = std::sqrt(1.0f / sample_rate_hz);
  gyro_walk_ = spec.gyro_bias_random_walk * root_dt;
  accel_walk_ = spec.accel_bias_random_walk * root_dt;
  const float steps = std::ldexp(1.0f, spec.bits - 1);  // signed full scale in LSBs
  gyro_lsb_ = spec.gyro_range / steps;
  accel_lsb_ = spec.accel_range / steps;
  gyro_bias_ = noise(spec.gyro_turn_on_bias);
  accel_bias_ = noise(spec.accel_turn_on_bias);
}

Vec3 ImuModel::noise(float sigma) {
  if (sigma <= 0.0f) return {};
  return Vec3{rng_.normal(), rng_.normal(), rng_.normal()} * sigma;
}

void ImuModel::observe(const Vec3& rate, const Vec3& specific_force,
                       const std::array<float, 4>& rotor_speed) {
  if (!primed_) {
    gyro_filtered_ = rate;
    accel_filtered_ = specific_force;
    primed_ = true;
  }
  gyro_filtered_ += (rate - gyro_filtered_) * dlpf_alpha_;
  accel_filtered_ += (specific_force - accel_filtered_) * dlpf_alpha_;
  for (std::size_t i = 0; i < 4; ++i) {
    rotor_phase_[i] += rotor_speed[i] * physics_dt_;
    if (rotor_phase_[i] >= kTwoPi) rotor_phase_[i] -= kTwoPi;  // w dt < 2 pi at any real rate
  }
  rotor_speed_ = rotor_speed;
}

Vec3 ImuModel::vibration() const {
  Vec3 v;
  if (spec_.vibration <= 0.0f) return v;
  for (std::size_t i = 0; i < 4; ++i) {
    const float w = rotor_speed_[i];
    if (w <= 0.0f) continue;
    // Rotor imbalance: amplitude ~ w^2, then the DLPF's gain at the rotor frequency w / 2 pi.
    const float k = 1e-3f * w;
    float a = spec_.vibration * k * k;
    if (spec_.dlpf_hz > 0.0f) {
      const float ratio = w / (kTwoPi * spec_.dlpf_hz);
      a /= std::sqrt(1.0f + ratio * ratio);
    }
    const float s = std::sin(rotor_phase_[i]);
    const float c = std::cos(rotor_phase_[i]);
    v += Vec3{a * s, a * c, 0.5f * a * (s + c)};
  }
  return v;
}

Vec3 ImuModel::clip_and_quantise(const Vec3& v, float range, float lsb) {
  auto q = [&](float x) { return std::round(std::clamp(x, -range, range - lsb) / lsb) * lsb; };
  return {q(v.x), q(v.y), q(v.z)};
}

ImuSample ImuModel::sample(std::uint64_t timestamp_us, const Quaternion& attitude) {
  gyro_bias_ += noise(gyro_walk_);
  accel_bias_ += noise(accel_walk_);
  ImuSample s;
  s.timestamp_us = timestamp_us;
  s.gyro_rad_s = clip_and_quantise(gyro_filtered_ + gyro_bias_ + noise(gyro_sigma_),
                                   spec_.gyro_range, gyro_lsb_);
  s.accel_m_s2 =
      clip_and_quantise(accel_filtered_ + vibration() + accel_bias_ + noise(accel_sigma_),
                        spec_.accel_range, accel_lsb_);
  s.mag_ut = rotate_inverse(attitude, field_ned) + noise(spec_.mag_noise);
  s.has_mag = true;
  s.healthy = true;
  return s;
}

}  // namespace swiftlet::sim
