#include "swiftlet/control/attitude_controller.h"

#include "swiftlet/math/scalar.h"

namespace swiftlet {

namespace {
PidSettings scaled(PidSettings s, float k) {
  s.kp *= k;
  s.ki *= k;
  s.kd *= k;
  s.kff *= k;
  s.integral_limit *= k;
  s.output_limit *= k;
  s.brake.gain *= k;
  return s;
}

template <typename T>
void copy_terms(const PidTerms<T>& t, float inv_scale, AxisTerms& out) {
  out.p = to_float(t.p) * inv_scale;
  out.i = to_float(t.i) * inv_scale;
  out.d = to_float(t.d) * inv_scale;
  out.ff = to_float(t.ff) * inv_scale;
  out.brake = to_float(t.brake) * inv_scale;
  out.selective_factor = to_float(t.selective_factor);
}
template <typename T>
PidInput<T> pid_input(const ControlFlags& flags, float setpoint, float measurement) {
  PidInput<T> in;
  in.setpoint = T(setpoint);
  in.measurement = T(measurement);
  in.allow_integration = flags.allow_integration;
  in.downstream_saturated = flags.mixer_saturated;
  return in;
}

// Single-loop structure (the paper's): angle error -> torque, with its terms.
template <typename T>
float single_loop_axis(Pid<T>& pid, const PidInput<T>& in, float inv_torque_scale,
                       AxisTerms& terms) {
  const float torque = to_float(pid.update(in)) * inv_torque_scale;
  copy_terms(pid.terms(), inv_torque_scale, terms);
  terms.output = torque;
  return torque;
}

// Cascade's outer loop: angle error -> rate set-point (deg/s), its terms in the angle_* fields.
template <typename T>
float angle_loop_axis(Pid<T>& pid, const PidInput<T>& in, AxisTerms& terms) {
  const float rate_setpoint = to_float(pid.update(in));
  const PidTerms<T>& t = pid.terms();
  terms.angle_p = to_float(t.p);
  terms.angle_i = to_float(t.i);
  terms.angle_d = to_float(t.d);
  terms.angle_brake = to_float(t.brake);
  terms.selective_factor = to_float(t.selective_factor);
  return rate_setpoint;
}

float betaflight_rate_axis(BetaflightStylePid& pid, float rate_setpoint, float gyro_dps,
                           float throttle, const ControlFlags& flags, AxisTerms& terms) {
  BetaflightStyleInput in;
  in.setpoint = rate_setpoint;
  in.gyro = gyro_dps;
  in.throttle = throttle;
  in.allow_integration = flags.allow_integration;
  in.downstream_saturated = flags.mixer_saturated;
  const float torque = pid.update(in);
  const BetaflightStyleTerms& t = pid.terms();
  terms.p = t.p;
  terms.i = t.i;
  terms.d = t.d;
  terms.ff = t.ff;
  terms.brake = 0.0f;
  return torque;
}

}  // namespace

template <typename T>
void PidBank<T>::configure(const AttitudeControllerSettings& s, float torque_scale) {
  for (int a = 0; a < 2; ++a) angle[a].configure(s.angle[a]);
  for (int a = 0; a < 3; ++a) rate[a].configure(scaled(s.rate[a], torque_scale));
  for (int a = 0; a < 2; ++a) single[a].configure(scaled(s.single[a], torque_scale));
}

template <typename T>
void PidBank<T>::reset() {
  for (Pid<T>& p : angle) p.reset();
  for (Pid<T>& p : rate) p.reset();
  for (Pid<T>& p : single) p.reset();
}

template struct PidBank<float>;
template struct PidBank<Q16>;

void AttitudeController::configure(const AttitudeControllerSettings& s) {
  if (s.fixed_point != s_.fixed_point) {  // switching banks: start the new one clean
    float_bank_.reset();
    fixed_bank_.reset();
  }
  // A different rate loop or structure starts clean; classical <-> hybrid keeps its state.
  if (uses_betaflight_rate_loop(s.law) != uses_betaflight_rate_loop(s_.law) ||
      s.structure != s_.structure) {
    reset();
  }
  s_ = s;
  float_bank_.configure(s, 1.0f);
  fixed_bank_.configure(s, kFixedTorqueScale);
  for (int a = 0; a < 3; ++a) betaflight_[a].configure(s.betaflight[a]);
}

void AttitudeController::reset() {
  float_bank_.reset();
  fixed_bank_.reset();
  for (BetaflightStylePid& p : betaflight_) p.reset();
  for (AxisTerms& t : terms_) t = {};
}

TorqueCommand AttitudeController::update(const AttitudeTarget& target, const AttitudeMeasurement& m,
                                         const ControlFlags& flags) {
  return s_.fixed_point ? run(fixed_bank_, target, m, flags) : run(float_bank_, target, m, flags);
}

// Roll and pitch through the outer loop (angle -> rate set-point, or angle -> torque in the
// single-loop structure), then every axis the outer loop did not finish through the rate loop.
template <typename T>
TorqueCommand AttitudeController::run(PidBank<T>& bank, const AttitudeTarget& target,
                                      const AttitudeMeasurement& m, const ControlFlags& flags) {
  constexpr float inv_torque_scale = kInvTorqueScale<T>;
  const bool single_loop = target.angle_mode && s_.structure == ControlStructure::kSingleLoop &&
                           !uses_betaflight_rate_loop(s_.law);
  float torque[3] = {0.0f, 0.0f, 0.0f};
  float rate_setpoint[3] = {target.roll, target.pitch, target.yaw_rate};
  const float angle_target[2] = {target.roll, target.pitch};
  const float angle_deg[2] = {m.roll_deg, m.pitch_deg};
  for (int a = 0; a < 2; ++a) {
    terms_[a] = {};
    if (!target.angle_mode) continue;
    PidInput<T> in = pid_input<T>(flags, angle_target[a], angle_deg[a]);
    in.measurement_rate = T(m.rate_dps[a]);  // body rate as the angle's rate (small angles)
    in.has_measurement_rate = true;
    if (single_loop) {
      torque[a] = single_loop_axis(bank.single[a], in, inv_torque_scale, terms_[a]);
    } else {
      rate_setpoint[a] = angle_loop_axis(bank.angle[a], in, terms_[a]);
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (a < 2 && single_loop) continue;
    if (a == 2) terms_[a] = {};
    terms_[a].rate_setpoint = rate_setpoint[a];
    if (uses_betaflight_rate_loop(s_.law)) {
      torque[a] = betaflight_rate_axis(betaflight_[a], rate_setpoint[a], m.rate_dps[a], m.throttle,
                                       flags, terms_[a]);
    } else {
      // D on the differenced gyro (angular acceleration): no measurement rate.
      const PidInput<T> in = pid_input<T>(flags, rate_setpoint[a], m.rate_dps[a]);
      const float keep_s = terms_[a].selective_factor;
      torque[a] = to_float(bank.rate[a].update(in)) * inv_torque_scale;
      copy_terms(bank.rate[a].terms(), inv_torque_scale, terms_[a]);
      if (a < 2) terms_[a].selective_factor = keep_s;  // S(e) of interest is the angle loop's
    }
    terms_[a].output = torque[a];
  }
  return {torque[0], torque[1], torque[2]};
}

}  // namespace swiftlet
