// LandDetector: on the ground, the support carries the weight, so the accelerometer reads
// about 1 g and the gyro is quiet while the commanded thrust is well below hover. In the air
// thrust below hover means the vehicle accelerates downward and reads less than 1 g — until
// drag balances it: a drone falling at its terminal speed reads ~1 g too, with a quiet gyro.
// So "still" alone is not "landed" (the simulator showed a failsafe descent disarmed at 0.5 m).
// The touchdown tells them apart: with thrust below hover, only an external push — the ground
// stopping the fall — reads more than 1 g + touchdown_excess_g. Landed when a touchdown has
// been seen since the throttle went low, and then all three still-conditions hold for
// `still_time_s`.
//
// Limitation (no barometer in the core's inputs): a landing so soft that it never reads
// 1 + touchdown_excess_g is not detected; FAILSAFE's max time then ends the flight.
#pragma once

namespace swiftlet {

struct LandDetectorSettings {
  float still_time_s = 0.5f;
  float max_rate_dps = 15.0f;
  float accel_tolerance_g = 0.15f;
  float throttle_margin = 0.2f;     // throttle < hover * (1 - margin)
  float touchdown_excess_g = 0.3f;  // a touchdown at 0.15 m/s over 20 ms reads 1.76 g
};

class LandDetector {
 public:
  void configure(const LandDetectorSettings& s) { s_ = s; }
  void reset() {
    still_s_ = 0.0f;
    touchdown_ = false;
  }
  // Returns true once landed.
  bool update(float throttle, float hover_throttle, float accel_g, float gyro_dps, float dt_s) {
    const bool low_throttle = throttle < hover_throttle * (1.0f - s_.throttle_margin);
    if (!low_throttle) {
      reset();
      return false;
    }
    if (accel_g > 1.0f + s_.touchdown_excess_g) touchdown_ = true;
    const float deviation = accel_g > 1.0f ? accel_g - 1.0f : 1.0f - accel_g;
    const bool still = gyro_dps < s_.max_rate_dps && deviation < s_.accel_tolerance_g;
    still_s_ = still && touchdown_ ? still_s_ + dt_s : 0.0f;
    return still_s_ >= s_.still_time_s;
  }

 private:
  LandDetectorSettings s_;
  float still_s_ = 0.0f;
  bool touchdown_ = false;
};

}  // namespace swiftlet
