// ImuModel: what an MEMS IMU (MPU-6050 preset) reports for the true motion. At the physics rate
// it runs the chip's digital low-pass (first-order model) on the true rate and specific force.
// At the sample rate it adds rotor vibration -- a sinusoid per rotor at its rotation phase,
// amplitude proportional to speed squared, attenuated by the low-pass's gain at the rotor
// frequency (computing it per physics step would cost 3x the trigonometry for the same
// aliased result) -- white noise of the datasheet density (sigma = N sqrt(f_s), the
// Gazebo/kalibr convention, sim_control_anchors.md §2.3), bias random walk and turn-on bias,
// then clips to the full-scale range and quantises to the ADC's bits. The magnetometer reads
// the local field (NED) plus noise.
#pragma once

#include <array>

#include "swiftlet/hal/imu_sample.h"
#include "swiftlet/math/quaternion.h"
#include "swiftlet/sim/random.h"
#include "swiftlet/sim/vehicle.h"

namespace swiftlet::sim {

class ImuModel {
 public:
  ImuModel(const ImuSpec& spec, float physics_dt, float sample_rate_hz, std::uint64_t seed);

  // Every physics step: the true body rate and specific force, and the rotor speeds.
  void observe(const Vec3& rate, const Vec3& specific_force,
               const std::array<float, 4>& rotor_speed);
  // At the sample rate: one reading.
  ImuSample sample(std::uint64_t timestamp_us, const Quaternion& attitude);

  Vec3 gyro_bias() const { return gyro_bias_; }
  Vec3 field_ned{20.0f, 0.0f, 45.0f};  // uT: north and down, mid-latitude Europe (IGRF, order of)

 private:
  Vec3 noise(float sigma);
  static Vec3 clip_and_quantise(const Vec3& v, float range, float lsb);
  Vec3 vibration() const;

  ImuSpec spec_;
  float physics_dt_;
  float dlpf_alpha_;
  float gyro_sigma_, accel_sigma_;
  float gyro_walk_, accel_walk_;  // per-sample random-walk step
  float gyro_lsb_, accel_lsb_;
  Random rng_;
  Vec3 gyro_filtered_, accel_filtered_;
  bool primed_ = false;
  Vec3 gyro_bias_, accel_bias_;
  std::array<float, 4> rotor_phase_{};
  std::array<float, 4> rotor_speed_{};
};

}  // namespace swiftlet::sim
