#include "swiftlet/control/betaflight_style_pid.h"

#include "swiftlet/math/scalar.h"

namespace swiftlet {

namespace {
float reciprocal_or_zero(float v) { return v > 0.0f ? 1.0f / v : 0.0f; }
}  // namespace

void BetaflightStylePid::configure(const BetaflightStyleSettings& s) {
  s_ = s;
  rate_hz_ = s.sample_rate_hz;
  dt_ = 1.0f / s.sample_rate_hz;
  inv_relax_threshold_ = reciprocal_or_zero(s.iterm_relax_threshold);
  inv_gyro_ref_ = reciprocal_or_zero(s.dmax_gyro_ref);
  inv_setpoint_ref_ = reciprocal_or_zero(s.dmax_setpoint_ref);
  alpha_lpf1_min_ = pt1_alpha(s.dterm_lpf1_min_hz, rate_hz_);
  alpha_lpf1_max_ = pt1_alpha(s.dterm_lpf1_max_hz, rate_hz_);
  relax_filter_.configure(s.iterm_relax_cutoff_hz, rate_hz_);
  dterm_lpf2_.configure(s.dterm_lpf2_hz, rate_hz_);
  ff_filter_.configure(s.ff_cutoff_hz, rate_hz_);
  boost_filter_.configure(s.dmax_smoothing_hz, rate_hz_);
  integral_ = clamp_of(integral_, -s.iterm_limit, s.iterm_limit);
}

void BetaflightStylePid::reset() {
  relax_filter_.reset();
  dterm_lpf1_.reset();
  dterm_lpf2_.reset();
  ff_filter_.reset();
  boost_filter_.reset();
  integral_ = 0.0f;
  has_previous_ = false;
  terms_ = {};
}

float BetaflightStylePid::update(const BetaflightStyleInput& in) {
  const float error = in.setpoint - in.gyro;
  terms_.p = s_.kp * error;

  // Filtered gyro for D, and the set-point derivative for feedforward and D-max.
  const float throttle = clamp_of(in.throttle, 0.0f, 1.0f);
  dterm_lpf1_.set_alpha(alpha_lpf1_min_ + (alpha_lpf1_max_ - alpha_lpf1_min_) * throttle);
  const float gyro_filtered = dterm_lpf2_.apply(dterm_lpf1_.apply(in.gyro));
  if (!has_previous_) {
    previous_gyro_ = gyro_filtered;
    previous_setpoint_ = in.setpoint;
    relax_filter_.reset(in.setpoint);
    has_previous_ = true;
  }
  const float gyro_accel = (gyro_filtered - previous_gyro_) * rate_hz_;        // deg/s^2
  const float setpoint_accel = (in.setpoint - previous_setpoint_) * rate_hz_;  // deg/s^2
  previous_gyro_ = gyro_filtered;
  previous_setpoint_ = in.setpoint;
  const float setpoint_derivative = ff_filter_.apply(setpoint_accel);
  terms_.ff = s_.kff * setpoint_derivative;

  // D-max boost: whichever of the two motion signals is larger, capped at 1 and smoothed.
  float boost = 0.0f;
  if (s_.d_max > s_.kd) {
    boost =
        max_of(abs_of(gyro_accel) * inv_gyro_ref_, abs_of(setpoint_derivative) * inv_setpoint_ref_);
    boost = min_of(boost, 1.0f);
  }
  terms_.d_boost = boost_filter_.apply(boost);
  const float kd = s_.kd + (max_of(s_.d_max, s_.kd) - s_.kd) * terms_.d_boost;
  terms_.d = -kd * gyro_accel;

  // I-term relax, set-point mode.
  const float setpoint_high_pass = abs_of(in.setpoint - relax_filter_.apply(in.setpoint));
  terms_.relax_factor = max_of(0.0f, 1.0f - setpoint_high_pass * inv_relax_threshold_);
  if (in.allow_integration) {
    const float next = clamp_of(integral_ + s_.ki * dt_ * error * terms_.relax_factor,
                                -s_.iterm_limit, s_.iterm_limit);
    if (!(in.downstream_saturated && abs_of(next) > abs_of(integral_))) integral_ = next;
  }
  terms_.i = integral_;

  terms_.output =
      clamp_of(terms_.p + terms_.i + terms_.d + terms_.ff, -s_.pidsum_limit, s_.pidsum_limit);
  return terms_.output;
}

}  // namespace swiftlet
