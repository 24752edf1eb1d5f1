#include "swiftlet/estimation/inertial_lowpass_ahrs.h"

#include <cmath>

#include "swiftlet/estimation/initial_attitude.h"
#include "swiftlet/math/angle.h"
#include "swiftlet/math/arctangent.h"
#include "swiftlet/math/reciprocal.h"
#include "swiftlet/math/scalar.h"

namespace swiftlet {

namespace {

// Rotation by the small angle vector theta (rad): second-order Taylor of exp, exact to
// |theta|^4 / 384 (1e-8 at 10 rad/s and 400 Hz), so no sin/cos per sample.
Quaternion small_rotation(const Vec3& theta) {
  const Vec3 half = theta * 0.5f;
  const float n2 = norm_squared(half);
  const float s = 1.0f - n2 * (1.0f / 6.0f);
  return {1.0f - 0.5f * n2, half.x * s, half.y * s, half.z * s};
}

Vec3 clamp_norm(const Vec3& v, float max_norm) {
  const float n2 = norm_squared(v);
  if (n2 <= max_norm * max_norm) return v;
  return v * (max_norm * inverse_sqrt(n2));
}

}  // namespace

void InertialLowPassAhrs::LowPass2::design(float tau_s, float sample_rate_hz) {
  const float dt = 1.0f / sample_rate_hz;  // configuration time only
  const float stage_tau = 0.5f * tau_s;
  alpha = dt / (stage_tau + dt);
}

InertialLowPassAhrs::InertialLowPassAhrs(const InertialLowPassSettings& s) { configure(s); }

void InertialLowPassAhrs::configure(const InertialLowPassSettings& s) {
  s_ = s;
  const float rate = s.sample_rate_hz > 0.0f ? s.sample_rate_hz : 400.0f;
  accel_lp_.design(s.tau_acc, rate);
  accel_alpha_ = accel_lp_.alpha;
  accel_lp_.design(s.startup_tau_acc, rate);
  startup_alpha_ = accel_lp_.alpha;
  accel_lp_.alpha = since_start_s_ < s.startup_time ? startup_alpha_ : accel_alpha_;
  accel_short_lp_.design(s.accel_reject_tau, rate);
  thrust_short_lp_.design(s.accel_reject_tau, rate);
  const float reject_sin = std::sin(deg_to_rad(s.accel_reject_deg));  // configuration only
  reject_sin2_ = reject_sin * reject_sin;
  rest_gyro_lp_.design(0.5f, rate);  // rest detection looks at the last ~0.5 s
  rest_accel_lp_.design(0.5f, rate);
  k_mag_ = s.tau_mag > 0.0f ? 1.0f / (s.tau_mag * rate) : 1.0f;
  k_bias_rest_ = s.tau_bias_rest > 0.0f ? 1.0f / (s.tau_bias_rest * rate) : 1.0f;
}

void InertialLowPassAhrs::reset() {
  initialised_ = false;
  has_seed_ = false;
  q_gyr_ = q_inc_ = tilt_ = attitude_ = Quaternion::identity();
  heading_ = Quaternion::identity();
  bias_ = {};
  rest_s_ = 0.0f;
  mag_candidate_s_ = 0.0f;
  mag_disturbed_ = false;
  heading_set_ = false;
}

Quaternion InertialLowPassAhrs::attitude() const { return attitude_; }

void InertialLowPassAhrs::initialise(const ImuSample& sample) {
  const bool use_mag = s_.use_magnetometer && sample.has_mag;
  // I = NED at start; a seed keeps the heading (and tilt) another filter had.
  const bool seeded = has_seed_;
  q_gyr_ = seeded ? normalized(seed_) : initial_attitude(sample.accel_m_s2, sample.mag_ut, use_mag);
  has_seed_ = false;
  heading_set_ = seeded;  // a seeded heading is corrected gradually, not snapped
  q_inc_ = heading_ = Quaternion::identity();
  tilt_ = attitude_ = q_gyr_;
  accel_lp_.reset_to(rotate(q_gyr_, sample.accel_m_s2));
  accel_short_lp_.reset_to(rotate(q_gyr_, sample.accel_m_s2));
  thrust_short_lp_.reset_to(-body_z_in_world(q_gyr_));
  rejected_s_ = 0.0f;
  recovering_ = false;
  since_start_s_ = seeded ? s_.startup_time : 0.0f;  // a seeded attitude needs no fast start
  accel_lp_.alpha = seeded ? accel_alpha_ : startup_alpha_;
  rest_gyro_lp_.reset_to(sample.gyro_rad_s);
  rest_accel_lp_.reset_to(sample.accel_m_s2);
  if (use_mag) {
    const Vec3 m = rotate(q_gyr_, sample.mag_ut);
    mag_norm_ref_ = norm(m);
    mag_dip_ref_ = std::atan2(m.z, std::sqrt(m.x * m.x + m.y * m.y));
  }
  initialised_ = true;
}

void InertialLowPassAhrs::update(const ImuSample& sample, float dt_s) {
  if (!initialised_) {
    if (norm_squared(sample.accel_m_s2) > 0.0f) initialise(sample);
    return;
  }
  update_rest(sample, dt_s);
  if (since_start_s_ < s_.startup_time) {
    since_start_s_ += dt_s;
    if (since_start_s_ >= s_.startup_time) accel_lp_.alpha = accel_alpha_;
  }

  // 1. Strapdown integration of the bias-corrected gyro.
  q_gyr_ = normalized(q_gyr_ * small_rotation((sample.gyro_rad_s - bias_) * dt_s));

  // 2. Inclination from the specific force low-passed in the almost-inertial frame, without
  // the samples taken while accelerating (3b in the header).
  const Vec3 specific_force_i = rotate(q_gyr_, sample.accel_m_s2);
  const bool rejected = accelerating_now(specific_force_i, dt_s);
  const Vec3 accel_i = rejected ? accel_lp_.s2 : accel_lp_.apply(specific_force_i);
  const Vec3 down = normalized(-rotate(q_inc_, accel_i));  // should be (0, 0, 1)
  const float w2 = 0.5f * (1.0f + down.z);
  const bool corrected = w2 > 1e-6f;
  Quaternion correction;
  if (corrected) {
    // w = sqrt(w2) and k = 0.5 / w from one inverse square root.
    const float inv_w = inverse_sqrt(w2);
    const float w = w2 * inv_w;
    const float k = 0.5f * inv_w;
    // Shortest rotation taking `down` to (0, 0, 1): axis down x z, half-angle identities.
    correction = {w, down.y * k, -down.x * k, 0.0f};
    q_inc_ = normalized(correction * q_inc_);
  }
  tilt_ = q_inc_ * q_gyr_;
  if (corrected && s_.bias_motion_gain > 0.0f && !at_rest()) {
    // The correction this tick, seen in the body frame: persistent parts are gyro drift.
    const Vec3 theta_earth{2.0f * correction.x, 2.0f * correction.y, 0.0f};
    const Vec3 theta_body = rotate_inverse(tilt_, theta_earth);
    bias_ = clamp_norm(bias_ - theta_body * s_.bias_motion_gain, deg_to_rad(s_.max_bias));
  }
  // Until a field sample sets it the heading is the identity, and the product would only copy
  // (the usual 6-axis flight).
  attitude_ = heading_set_ ? heading_ * tilt_ : tilt_;

  // 3. Heading from the magnetometer, about the vertical only.
  if (s_.use_magnetometer && sample.has_mag && norm_squared(sample.mag_ut) > 0.0f &&
      update_heading(sample.mag_ut, dt_s)) {
    attitude_ = heading_ * tilt_;
  }
}

bool InertialLowPassAhrs::accelerating_now(const Vec3& accel_i, float dt_s) {
  const Vec3 recent = accel_short_lp_.apply(accel_i);
  if (s_.accel_reject_deg <= 0.0f || since_start_s_ < s_.startup_time) {
    thrust_short_lp_.reset_to(-body_z_in_world(q_gyr_));
    return false;
  }
  const Vec3& vertical = accel_lp_.s2;
  // The thrust axis (body -z in I, the drag-free prediction of a multirotor's specific force)
  // through the same low-pass, so that both lag alike while the vehicle tilts.
  const Vec3 thrust_axis = thrust_short_lp_.apply(-body_z_in_world(q_gyr_));
  // Angles compared through sin^2 = |a x b|^2 / (|a|^2 |b|^2), cross-multiplied: no square
  // root, no division (sin^2 does not tell 10 deg from 170, hence the two hemisphere tests).
  // Rejected: further than the threshold from the vertical and less than sqrt(1/8) ~ 0.35 times as
  // far from the thrust axis. The factor and the 0.5 s decision low-pass are the ones that left the
  // four BROAD trials' scores unchanged while holding the forward-flight error below 2 deg
  // (docs/ahrs.md).
  const float r2 = norm_squared(recent), v2 = norm_squared(vertical);
  const float t2 = norm_squared(thrust_axis);
  const float sin2_vertical_scaled = norm_squared(cross(recent, vertical));   // x r2 v2
  const float sin2_thrust_scaled = norm_squared(cross(recent, thrust_axis));  // x r2 t2
  const bool pushed = dot(recent, vertical) > 0.0f && dot(recent, thrust_axis) > 0.0f &&
                      sin2_vertical_scaled > reject_sin2_ * r2 * v2 &&
                      sin2_thrust_scaled * v2 < 0.125f * sin2_vertical_scaled * t2;
  if (!pushed) {
    rejected_s_ = 0.0f;
    recovering_ = false;
    return false;
  }
  if (recovering_) return false;
  rejected_s_ += dt_s;
  if (rejected_s_ >= s_.accel_reject_recovery) recovering_ = true;
  return !recovering_;
}

void InertialLowPassAhrs::update_rest(const ImuSample& sample, float dt_s) {
  const Vec3 gyro_lp = rest_gyro_lp_.apply(sample.gyro_rad_s);
  const Vec3 accel_lp = rest_accel_lp_.apply(sample.accel_m_s2);
  const float gyro_th = deg_to_rad(s_.rest_gyro_threshold);
  const bool steady = norm_squared(sample.gyro_rad_s - gyro_lp) < gyro_th * gyro_th &&
                      norm_squared(sample.gyro_rad_s - bias_) < 4.0f * gyro_th * gyro_th &&
                      norm_squared(sample.accel_m_s2 - accel_lp) <
                          s_.rest_accel_threshold * s_.rest_accel_threshold;
  rest_s_ = steady ? rest_s_ + dt_s : 0.0f;
  if (at_rest()) {
    bias_ = clamp_norm(bias_ + (gyro_lp - bias_) * k_bias_rest_, deg_to_rad(s_.max_bias));
  }
}

bool InertialLowPassAhrs::update_heading(const Vec3& mag, float dt_s) {
  const Vec3 m = rotate(attitude_, mag);  // field in NED as currently estimated
  const float horizontal = square_root(m.x * m.x + m.y * m.y);
  const float field = norm(m);
  const float dip = arctangent2(m.z, horizontal);
  const float dip_tol = deg_to_rad(s_.mag_dip_tolerance);
  const bool matches_reference =
      abs_of(field - mag_norm_ref_) <= s_.mag_norm_tolerance * mag_norm_ref_ &&
      abs_of(dip - mag_dip_ref_) <= dip_tol;
  mag_disturbed_ = !matches_reference;
  if (mag_disturbed_) {
    // A different but steady field (new surroundings) becomes the reference after a while.
    const bool matches_candidate =
        mag_candidate_s_ > 0.0f &&
        abs_of(field - mag_norm_candidate_) <= s_.mag_norm_tolerance * mag_norm_candidate_ &&
        abs_of(dip - mag_dip_candidate_) <= dip_tol;
    if (!matches_candidate) {
      mag_norm_candidate_ = field;
      mag_dip_candidate_ = dip;
      mag_candidate_s_ = 0.0f;
    }
    mag_candidate_s_ += dt_s;
    if (mag_candidate_s_ < s_.mag_reference_time) return false;
    mag_norm_ref_ = mag_norm_candidate_;
    mag_dip_ref_ = mag_dip_candidate_;
    mag_disturbed_ = false;
  }
  mag_candidate_s_ = 0.0f;
  if (horizontal <= 0.0f) return false;
  // Heading error: the field's horizontal direction should be north (+x).
  const float error = -arctangent2(m.y, m.x);
  if (!heading_set_) {  // first field sample: take its heading at once (sin/cos once)
    heading_ = from_axis_angle({0.0f, 0.0f, 1.0f}, error) * heading_;
    heading_set_ = true;
    return true;
  }
  // Small step: (1, 0, 0, step/2) normalised is the rotation to second order.
  heading_ = normalized(Quaternion{1.0f, 0.0f, 0.0f, 0.5f * error * k_mag_} * heading_);
  return true;
}

}  // namespace swiftlet
