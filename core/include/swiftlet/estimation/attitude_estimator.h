// AttitudeEstimator: the interface every attitude filter implements (Madgwick and the improved
// estimator arrive with the AHRS work). The FlightController only sees this.
#pragma once

#include "swiftlet/hal/imu_sample.h"
#include "swiftlet/math/quaternion.h"

namespace swiftlet {

class AttitudeEstimator {
 public:
  virtual void reset() = 0;
  // dt_s: time since the previous sample (variable; the controller clamps outliers).
  virtual void update(const ImuSample& sample, float dt_s) = 0;
  virtual Quaternion attitude() const = 0;  // body -> world (FRD body, NED world)
  // True once initialised and settled enough to fly on (arming requires it).
  virtual bool ready() const = 0;

 protected:
  ~AttitudeEstimator() = default;
};

}  // namespace swiftlet
