// InertialLowPassAhrs: the improved estimator, in the style of VQF (D. Laidig, T. Seel,
// "VQF: Highly accurate IMU orientation estimation with bias estimation and magnetic
// disturbance rejection", Information Fusion 91, 2023), written from the paper's description:
//
// 1. Strapdown: integrate the bias-corrected gyro into q_gyr (body -> an almost-inertial frame I).
// 2. Inclination: rotate the specific force into I and low-pass it there (second order, mean
//    delay tau_acc). In an inertial frame linear accelerations average out
//    (velocity stays bounded) while gravity stays put, so thrust-induced acceleration, vibration
//    and taps are filtered without delaying the attitude itself; the correction q_inc (I -> a
//    heading-free earth frame) turns the filtered vector to vertical.
// 3. Heading (9-axis): the magnetometer only turns the frame about the vertical (delta, first
//    order with tau_mag), so magnetic disturbances never tilt the estimate; samples whose field
//    norm or dip deviate from the learnt reference are rejected.
// 3b. Thrust rejection: a multirotor that tilts under attitude hold accelerates until drag
//    builds up, and meanwhile its accelerometer reads thrust alone: the specific force lies
//    along the thrust axis (body -z, the drag-free prediction) instead of the vertical, and
//    the low-pass would average that acceleration into a tilt error. So a sample is left out
//    of the low-pass (the gyro carries the attitude) while the specific force, low-passed
//    over accel_reject_tau, is further than accel_reject_deg from the filtered vertical and
//    less than ~0.35 times as far from the thrust axis. Handheld motion (BROAD) rarely meets
//    the second condition, so its scores do not move. After accel_reject_recovery of
//    continuous rejection samples count again until the two agree, so a wrong estimate still
//    recovers (x-io Fusion's acceleration rejection has the same recovery trigger).
// 4. Gyro bias: while at rest (gyro and accelerometer steady for rest_time) the bias follows the
//    gyro reading with tau_bias_rest; in motion it is corrected slowly from the inclination
//    correction itself (the part of the correction that persists is gyro drift).
//
// Output: body -> NED. One reciprocal square root per normalisation; the filter coefficients
// are computed once for the configured sample rate.
#pragma once

#include "swiftlet/estimation/attitude_estimator.h"

namespace swiftlet {

struct InertialLowPassSettings {
  float sample_rate_hz = 400.0f;  // Hz, for the filter coefficients
  float tau_acc = 3.0f;           // s, inertial-frame accelerometer low-pass
  // Start-up: the first estimate comes from one (possibly vibrating) sample, so for this long
  // the low-pass runs with startup_tau_acc to settle quickly (Fusion's start-up gain ramp,
  // x-io Fusion README, does the same job).
  float startup_time = 2.0f;           // s
  float startup_tau_acc = 0.3f;        // s
  float tau_mag = 9.0f;                // s, heading correction
  float accel_reject_deg = 2.0f;       // deg; 0 turns acceleration rejection off
  float accel_reject_tau = 0.5f;       // s, low-pass of the specific force for the decision
  float accel_reject_recovery = 1.0f;  // s of continuous rejection before samples count again
  bool use_magnetometer = false;
  float rest_time = 1.5f;             // s of steadiness before rest is declared
  float rest_gyro_threshold = 2.0f;   // deg/s: |gyro - its low-pass| and |gyro - bias|
  float rest_accel_threshold = 0.5f;  // m/s^2: |accel - its low-pass|
  float tau_bias_rest = 3.0f;         // s, bias tracking at rest
  float bias_motion_gain = 0.0f;      // 1/s: drift correction from inclination corrections
  float max_bias = 5.0f;              // deg/s, clamp of the estimated bias
  float mag_norm_tolerance = 0.1f;    // relative
  float mag_dip_tolerance = 10.0f;    // deg
  float mag_reference_time = 20.0f;   // s: a steady new field becomes the reference
};

class InertialLowPassAhrs final : public AttitudeEstimator {
 public:
  explicit InertialLowPassAhrs(const InertialLowPassSettings& s = {});

  void configure(const InertialLowPassSettings& s);
  const InertialLowPassSettings& settings() const { return s_; }

  // Restarts from a known attitude at the next sample (filters re-initialised there), e.g. when
  // this filter takes over from another in flight or its coefficients change.
  void start_from(const Quaternion& q) {
    seed_ = q;
    has_seed_ = true;
    initialised_ = false;
  }

  void reset() override;
  void update(const ImuSample& sample, float dt_s) override;
  Quaternion attitude() const override;
  bool ready() const override { return initialised_; }

  Vec3 gyro_bias() const { return bias_; }  // rad/s
  bool at_rest() const { return rest_s_ >= s_.rest_time; }
  bool magnetic_disturbance() const { return mag_disturbed_; }

 private:
  // Second-order low-pass as two cascaded first-order stages of tau/2 each (mean delay tau).
  // VQF uses a second-order Butterworth; with cut-offs near 0.1 Hz at 400 Hz its poles sit
  // within 0.002 of 1 and single-precision rounding in the recursion accumulates into degrees
  // of tilt at rest (measured: 2.9 deg after 10 s). Cascaded y += a (x - y) stages cannot
  // accumulate rounding: their error stays below eps |y| / a.
  struct LowPass2 {
    float alpha = 1.0f;
    Vec3 s1, s2;
    void design(float tau_s, float sample_rate_hz);
    void reset_to(const Vec3& steady) { s1 = s2 = steady; }
    Vec3 apply(const Vec3& x) {
      s1 += (x - s1) * alpha;
      s2 += (s1 - s2) * alpha;
      return s2;
    }
  };

  void initialise(const ImuSample& sample);
  void update_rest(const ImuSample& sample, float dt_s);
  bool update_heading(const Vec3& mag, float dt_s);  // true when it turned heading_

  InertialLowPassSettings s_;
  bool initialised_ = false;
  bool has_seed_ = false;
  Quaternion seed_;
  Quaternion q_gyr_;          // body -> I
  Quaternion q_inc_;          // I -> heading-free earth frame
  Quaternion heading_;        // about down: the heading-free frame -> NED (magnetic north)
  Quaternion tilt_;           // q_inc_ q_gyr_: body -> heading-free earth frame
  Quaternion attitude_;       // heading_ tilt_, kept up to date so attitude() costs nothing
  bool heading_set_ = false;  // false: heading_ is the identity (no field sample taken yet)
  Vec3 bias_;
  // True when this sample is thrust, not gravity (3b above; never during start-up).
  bool accelerating_now(const Vec3& accel_i, float dt_s);

  LowPass2 accel_lp_;         // specific force in I
  LowPass2 accel_short_lp_;   // the same, over accel_reject_tau: the rejection decision
  LowPass2 thrust_short_lp_;  // the thrust axis (body -z) in I, through the same low-pass
  float reject_sin2_ = 0.0f;  // sin^2(accel_reject_deg)
  float rejected_s_ = 0.0f;   // continuous rejection so far
  bool recovering_ = false;   // past accel_reject_recovery: taking samples until they agree
  LowPass2 rest_gyro_lp_;     // body gyro, for rest detection
  LowPass2 rest_accel_lp_;
  float rest_s_ = 0.0f;
  float since_start_s_ = 0.0f;
  float accel_alpha_ = 1.0f, startup_alpha_ = 1.0f;
  float k_mag_ = 0.0f;  // dt / tau_mag at the configured rate
  float k_bias_rest_ = 0.0f;
  float mag_norm_ref_ = 0.0f, mag_dip_ref_ = 0.0f;
  float mag_candidate_s_ = 0.0f;
  float mag_norm_candidate_ = 0.0f, mag_dip_candidate_ = 0.0f;
  bool mag_disturbed_ = false;
};

}  // namespace swiftlet
