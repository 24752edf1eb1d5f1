// LandDetector: on the ground, the support carries the weight, so the accelerometer reads
// about 1 g and the gyro is quiet while the commanded thrust is well below hover. In the air
// thrust below hover means the vehicle accelerates downward and reads less than 1 g. Landed
// when all three hold for `still_time_s`.
//
// Limitation (no barometer in the core's inputs): a slow descent at nearly hover thrust also
// reads ~1 g; the throttle margin keeps that case out, and FAILSAFE's max time bounds the rest.
#pragma once

namespace swiftlet {

struct LandDetectorSettings {
  float still_time_s = 0.5f;
  float max_rate_dps = 15.0f;
  float accel_tolerance_g = 0.15f;
  float throttle_margin = 0.2f;  // throttle < hover * (1 - margin)
};

class LandDetector {
 public:
  void configure(const LandDetectorSettings& s) { s_ = s; }
  void reset() { still_s_ = 0.0f; }
  // Returns true once landed.
  bool update(float throttle, float hover_throttle, float accel_g, float gyro_dps, float dt_s) {
    const float deviation = accel_g > 1.0f ? accel_g - 1.0f : 1.0f - accel_g;
    const bool still = gyro_dps < s_.max_rate_dps && deviation < s_.accel_tolerance_g &&
                       throttle < hover_throttle * (1.0f - s_.throttle_margin);
    still_s_ = still ? still_s_ + dt_s : 0.0f;
    return still_s_ >= s_.still_time_s;
  }

 private:
  LandDetectorSettings s_;
  float still_s_ = 0.0f;
};

}  // namespace swiftlet
