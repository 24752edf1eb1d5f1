// BetaflightStylePid: a per-axis rate controller in the style of Betaflight's "2DOF PID",
// written from the description in ../shared/research/sim_control_anchors.md §4 (no Betaflight
// code), as a strong baseline for the hybrid PID experiments:
//
// - P on the rate error;
// - I on a "relaxed" error: while the set-point moves fast (|sp - PT1(sp)| large) integration
//   slows, factor max(0, 1 - |sp - PT1(sp)| / threshold), so I does not wind up during flips;
// - D on the measured rate only (no set-point kick), the gyro passing a dynamic PT1 whose
//   cut-off follows throttle (min..max Hz) and a static PT1;
// - D-max: D rises from kd toward d_max while the gyro accelerates or the set-point moves
//   quickly, with the boost itself smoothed;
// - feedforward on the smoothed set-point derivative;
// - I clamped to a fraction of the PID-sum limit, the sum clamped.
#pragma once

#include "swiftlet/control/low_pass.h"

namespace swiftlet {

struct BetaflightStyleSettings {
  float kp = 0.0f;     // output per deg/s
  float ki = 0.0f;     // output per deg
  float kd = 0.0f;     // output per deg/s^2
  float d_max = 0.0f;  // D-max gain (>= kd; <= kd disables the boost)
  float kff = 0.0f;    // output per deg/s^2 of set-point change
  float iterm_relax_cutoff_hz = 15.0f;
  float iterm_relax_threshold = 40.0f;  // deg/s of set-point high-pass giving zero integration
  float iterm_limit = 0.4f;             // |I| bound, output units
  float pidsum_limit = 0.5f;            // |P+I+D+F| bound, output units
  float dterm_lpf1_min_hz = 75.0f;      // dynamic PT1 cut-off at zero throttle
  float dterm_lpf1_max_hz = 150.0f;     // ... and at full throttle
  float dterm_lpf2_hz = 150.0f;         // static PT1 (0 = off)
  float ff_cutoff_hz = 30.0f;           // PT1 on the set-point derivative
  float dmax_gyro_ref = 2000.0f;        // deg/s^2 of gyro acceleration giving full D-max boost
  float dmax_setpoint_ref = 2000.0f;    // deg/s^2 of set-point change giving full boost
  float dmax_smoothing_hz = 35.0f;      // PT1 on the boost factor
  float sample_rate_hz = 400.0f;
};

struct BetaflightStyleInput {
  float setpoint = 0.0f;  // deg/s
  float gyro = 0.0f;      // deg/s
  float throttle = 0.0f;  // [0, 1], drives the dynamic D filter
  bool allow_integration = true;
  bool downstream_saturated = false;
};

struct BetaflightStyleTerms {
  float p = 0.0f, i = 0.0f, d = 0.0f, ff = 0.0f, output = 0.0f;
  float relax_factor = 1.0f;  // 1 = full integration
  float d_boost = 0.0f;       // 0..1 of the way from kd to d_max
};

class BetaflightStylePid {
 public:
  void configure(const BetaflightStyleSettings& s);
  void reset();
  float update(const BetaflightStyleInput& in);
  const BetaflightStyleTerms& terms() const { return terms_; }

 private:
  BetaflightStyleSettings s_;
  float dt_ = 0.0025f;
  float rate_hz_ = 400.0f;
  float inv_relax_threshold_ = 0.0f;
  float inv_gyro_ref_ = 0.0f;
  float inv_setpoint_ref_ = 0.0f;
  // Dynamic cut-off: the PT1 coefficient is interpolated between the two end points rather
  // than recomputed (that would divide per sample); within 3 % of the exact alpha for the
  // default 75-150 Hz at 400 Hz.
  float alpha_lpf1_min_ = 1.0f;
  float alpha_lpf1_max_ = 1.0f;

  LowPass<float> relax_filter_;
  LowPass<float> dterm_lpf1_;
  LowPass<float> dterm_lpf2_;
  LowPass<float> ff_filter_;
  LowPass<float> boost_filter_;
  float integral_ = 0.0f;
  float previous_gyro_ = 0.0f;
  float previous_setpoint_ = 0.0f;
  bool has_previous_ = false;
  BetaflightStyleTerms terms_;
};

}  // namespace swiftlet
