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
  return s_.fixed_point ? run(fixed_bank_, 1.0f / kFixedTorqueScale, target, m, flags)
                        : run(float_bank_, 1.0f, target, m, flags);
}

template <typename T>
TorqueCommand AttitudeController::run(PidBank<T>& bank, float inv_scale,
                                      const AttitudeTarget& target, const AttitudeMeasurement& m,
                                      const ControlFlags& flags) {
  const float angle_deg[2] = {m.roll_deg, m.pitch_deg};
  const float angle_target[2] = {target.roll, target.pitch};
  float torque[3] = {0.0f, 0.0f, 0.0f};
  float rate_setpoint[3] = {target.roll, target.pitch, target.yaw_rate};

  PidInput<T> in;
  in.allow_integration = flags.allow_integration;
  in.downstream_saturated = flags.mixer_saturated;

  const bool single_loop = target.angle_mode && s_.structure == ControlStructure::kSingleLoop &&
                           !uses_betaflight_rate_loop(s_.law);
  for (int a = 0; a < 2; ++a) {
    terms_[a] = {};
    if (!target.angle_mode) continue;
    in.setpoint = T(angle_target[a]);
    in.measurement = T(angle_deg[a]);
    in.measurement_rate = T(m.rate_dps[a]);  // body rate as the angle's rate (small angles)
    in.has_measurement_rate = true;
    Pid<T>& outer = single_loop ? bank.single[a] : bank.angle[a];
    const float out = to_float(outer.update(in));
    const PidTerms<T>& t = outer.terms();
    if (single_loop) {
      torque[a] = out * inv_scale;
      copy_terms(t, inv_scale, terms_[a]);
      terms_[a].output = torque[a];
    } else {
      rate_setpoint[a] = out;
      terms_[a].angle_p = to_float(t.p);
      terms_[a].angle_i = to_float(t.i);
      terms_[a].angle_d = to_float(t.d);
      terms_[a].angle_brake = to_float(t.brake);
      terms_[a].selective_factor = to_float(t.selective_factor);
    }
  }

  for (int a = 0; a < 3; ++a) {
    if (a < 2 && single_loop) continue;
    if (a == 2) terms_[a] = {};
    terms_[a].rate_setpoint = rate_setpoint[a];
    if (uses_betaflight_rate_loop(s_.law)) {
      BetaflightStyleInput bi;
      bi.setpoint = rate_setpoint[a];
      bi.gyro = m.rate_dps[a];
      bi.throttle = m.throttle;
      bi.allow_integration = flags.allow_integration;
      bi.downstream_saturated = flags.mixer_saturated;
      torque[a] = betaflight_[a].update(bi);
      const BetaflightStyleTerms& t = betaflight_[a].terms();
      terms_[a].p = t.p;
      terms_[a].i = t.i;
      terms_[a].d = t.d;
      terms_[a].ff = t.ff;
      terms_[a].brake = 0.0f;
    } else {
      in.setpoint = T(rate_setpoint[a]);
      in.measurement = T(m.rate_dps[a]);
      in.has_measurement_rate = false;  // D on the differenced gyro (angular acceleration)
      torque[a] = to_float(bank.rate[a].update(in)) * inv_scale;
      const float keep_s = terms_[a].selective_factor;
      copy_terms(bank.rate[a].terms(), inv_scale, terms_[a]);
      if (a < 2) terms_[a].selective_factor = keep_s;  // S(e) of interest is the angle loop's
    }
    terms_[a].output = torque[a];
  }
  return {torque[0], torque[1], torque[2]};
}

}  // namespace swiftlet
