// AttitudeController: the cascade. Angle loop (PID on attitude error, degrees) -> rate
// set-point -> rate loop (PID or Betaflight-style on gyro, deg/s) -> normalised torque, for roll
// and pitch; yaw is rate-controlled. In single-loop structure (the seed paper's) the roll/pitch
// angle error drives the torque directly, with D from the gyro.
//
// Float and Q15.16 fixed-point PID banks sit side by side; `fixed_point` picks one. Loops whose
// output is a torque (|u| <= 1) run the fixed bank scaled by kFixedTorqueScale so their small
// gains (Ki dt ~ 1e-4) keep resolution in 16 fraction bits.
#pragma once

#include <cstdint>

#include "swiftlet/control/attitude_types.h"
#include "swiftlet/control/betaflight_style_pid.h"
#include "swiftlet/control/pid.h"
#include "swiftlet/math/fixed_point.h"

namespace swiftlet {

struct AttitudeControllerSettings {
  ControlStructure structure = ControlStructure::kCascade;
  ControlLaw law = ControlLaw::kClassical;
  bool fixed_point = false;
  PidSettings angle[2];   // roll, pitch: deg -> deg/s (output_limit = rate set-point limit)
  PidSettings rate[3];    // roll, pitch, yaw: deg/s -> torque
  PidSettings single[2];  // roll, pitch: deg -> torque
  BetaflightStyleSettings betaflight[3];
};

inline constexpr float kFixedTorqueScale = 1000.0f;
// What a bank's torque output is multiplied by: a constant, so the float bank's 1 folds away.
template <typename T>
inline constexpr float kInvTorqueScale = 1.0f / kFixedTorqueScale;
template <>
inline constexpr float kInvTorqueScale<float> = 1.0f;

template <typename T>
struct PidBank {
  Pid<T> angle[2];
  Pid<T> rate[3];
  Pid<T> single[2];
  void configure(const AttitudeControllerSettings& s, float torque_scale);
  void reset();
};

class AttitudeController {
 public:
  void configure(const AttitudeControllerSettings& s);  // keeps state (in-flight tuning)
  void reset();
  TorqueCommand update(const AttitudeTarget& target, const AttitudeMeasurement& m,
                       const ControlFlags& flags);
  const AxisTerms& terms(int axis) const { return terms_[axis]; }
  const AttitudeControllerSettings& settings() const { return s_; }

 private:
  template <typename T>
  TorqueCommand run(PidBank<T>& bank, const AttitudeTarget& target, const AttitudeMeasurement& m,
                    const ControlFlags& flags);

  AttitudeControllerSettings s_;
  PidBank<float> float_bank_;
  PidBank<Q16> fixed_bank_;
  BetaflightStylePid betaflight_[3];
  AxisTerms terms_[3];
};

}  // namespace swiftlet
