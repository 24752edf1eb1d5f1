// Pid<T>: the hybrid PID of the seed paper, one axis, generic over float and Fixed<F>:
//
//   u = Kp e + Ki integral(e dt) + Kd S(e) de/dt + u_b  (+ Kff setpoint, optional)
//
// S(e) is the selective derivative factor (selective_derivative.h) and u_b the feedforward
// braking pulse (feedforward_brake.h). With S disabled and k_b = 0 it is the classical PID:
// one class, two configurations.
//
// Design choices:
// - de/dt is taken on the measurement, not the error (-dy/dt), so a set-point step gives no
//   derivative kick. When the sensor measures the rate directly (gyro for the angle loop) that
//   rate is used instead of differencing.
// - Internally the derivative is a per-tick change and the gains are pre-scaled (Ki dt, Kd/dt):
//   no divide per sample, and the fixed-point variant never holds a large deg/s^2 number.
// - Anti-windup: the integral is clamped to +-integral_limit, and integration is conditional:
//   it pauses while the output is clipped in the error's direction, and while an outer stage
//   (the mixer) reports saturation and the step would grow |I|.
#pragma once

#include "swiftlet/control/feedforward_brake.h"
#include "swiftlet/control/low_pass.h"
#include "swiftlet/control/selective_derivative.h"
#include "swiftlet/math/scalar.h"

namespace swiftlet {

struct PidSettings {
  float kp = 0.0f;              // output per error unit
  float ki = 0.0f;              // output per (error unit * s)
  float kd = 0.0f;              // output per (error unit / s)
  float kff = 0.0f;             // output per set-point unit
  float integral_limit = 0.0f;  // |I| bound, output units
  float output_limit = 1.0f;    // |u| bound, output units
  float d_cutoff_hz = 0.0f;     // PT1 on de/dt; 0 = unfiltered
  float sample_rate_hz = 400.0f;
  SelectiveDerivativeSettings selective;
  BrakeSettings brake;
};

template <typename T>
struct PidInput {
  T setpoint = T(0.0f);
  T measurement = T(0.0f);
  T measurement_rate = T(0.0f);  // d(measurement)/dt, used when has_measurement_rate
  bool has_measurement_rate = false;
  bool allow_integration = true;      // false on the ground / at idle throttle
  bool downstream_saturated = false;  // the mixer could not deliver last tick's command
};

// The same input in another scalar type (float -> Q16 for the fixed-point variant).
template <typename To, typename From>
constexpr PidInput<To> convert_input(const PidInput<From>& in) {
  PidInput<To> out;
  out.setpoint = To(to_float(in.setpoint));
  out.measurement = To(to_float(in.measurement));
  out.measurement_rate = To(to_float(in.measurement_rate));
  out.has_measurement_rate = in.has_measurement_rate;
  out.allow_integration = in.allow_integration;
  out.downstream_saturated = in.downstream_saturated;
  return out;
}

// Each term of the last update, for telemetry and tests.
template <typename T>
struct PidTerms {
  T p = T(0.0f);
  T i = T(0.0f);
  T d = T(0.0f);
  T brake = T(0.0f);
  T ff = T(0.0f);
  T output = T(0.0f);
  T selective_factor = T(1.0f);
};

template <typename T>
class Pid {
 public:
  // Takes new gains and limits without resetting the state (in-flight tuning); the integral is
  // re-clamped to the new limit.
  void configure(const PidSettings& s) {
    const float dt = 1.0f / s.sample_rate_hz;  // configuration time: the one divide
    kp_ = T(s.kp);
    ki_dt_ = T(s.ki * dt);
    kd_per_tick_ = T(s.kd * s.sample_rate_hz);
    kff_ = T(s.kff);
    dt_ = T(dt);
    integral_limit_ = T(s.integral_limit);
    output_limit_ = T(s.output_limit);
    d_filter_.configure(s.d_cutoff_hz, s.sample_rate_hz);
    selective_.configure(s.selective);
    brake_.configure(s.brake, s.sample_rate_hz);
    integral_ = clamp_of(integral_, -integral_limit_, integral_limit_);
  }

  void reset() {
    integral_ = T(0.0f);
    last_output_ = T(0.0f);
    output_clipped_ = false;
    has_previous_ = false;
    d_filter_.reset();
    brake_.reset();
    terms_ = {};
  }

  T update(const PidInput<T>& in) {
    const T error = in.setpoint - in.measurement;

    // de over one tick, on the measurement: de/dt = -dy/dt for a held set-point.
    T error_change = T(0.0f);
    if (in.has_measurement_rate) {
      error_change = -(in.measurement_rate * dt_);
    } else if (has_previous_) {
      error_change = -(in.measurement - previous_measurement_);
    }
    previous_measurement_ = in.measurement;
    has_previous_ = true;
    const T filtered_change = d_filter_.apply(error_change);

    terms_.selective_factor = selective_.factor(error);
    terms_.p = kp_ * error;
    terms_.d = kd_per_tick_ * terms_.selective_factor * filtered_change;
    terms_.brake = brake_.update(error, filtered_change);
    terms_.ff = kff_ * in.setpoint;

    integrate(error, in);
    terms_.i = integral_;

    const T unclipped = terms_.p + terms_.i + terms_.d + terms_.brake + terms_.ff;
    terms_.output = clamp_of(unclipped, -output_limit_, output_limit_);
    output_clipped_ = !(terms_.output == unclipped);
    last_output_ = terms_.output;
    return terms_.output;
  }

  const PidTerms<T>& terms() const { return terms_; }
  T integral() const { return integral_; }
  const FeedforwardBrake<T>& brake() const { return brake_; }

 private:
  void integrate(T error, const PidInput<T>& in) {
    if (!in.allow_integration) return;
    const T step = ki_dt_ * error;
    if (step == T(0.0f)) return;
    // Conditional integration: do not push further into our own output clip...
    if (output_clipped_ && sign_int(step) == sign_int(last_output_)) return;
    const T next = clamp_of(integral_ + step, -integral_limit_, integral_limit_);
    // ...nor grow |I| while the mixer cannot deliver what we already ask for.
    if (in.downstream_saturated && abs_of(next) > abs_of(integral_)) return;
    integral_ = next;
  }

  T kp_ = T(0.0f);
  T ki_dt_ = T(0.0f);
  T kd_per_tick_ = T(0.0f);
  T kff_ = T(0.0f);
  T dt_ = T(0.0025f);
  T integral_limit_ = T(0.0f);
  T output_limit_ = T(1.0f);

  T integral_ = T(0.0f);
  T previous_measurement_ = T(0.0f);
  T last_output_ = T(0.0f);
  bool has_previous_ = false;
  bool output_clipped_ = false;
  LowPass<T> d_filter_;
  SelectiveDerivative<T> selective_;
  FeedforwardBrake<T> brake_;
  PidTerms<T> terms_;
};

}  // namespace swiftlet
