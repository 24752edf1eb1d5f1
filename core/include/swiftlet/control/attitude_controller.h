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

#include "swiftlet/control/betaflight_style_pid.h"
#include "swiftlet/control/pid.h"
#include "swiftlet/math/fixed_point.h"

namespace swiftlet {

enum class ControlStructure : std::uint8_t { kCascade = 0, kSingleLoop = 1 };
enum class RateLaw : std::uint8_t { kPid = 0, kBetaflightStyle = 1 };
enum Axis : int { kRoll = 0, kPitch = 1, kYaw = 2 };

struct AttitudeControllerSettings {
  ControlStructure structure = ControlStructure::kCascade;
  RateLaw rate_law = RateLaw::kPid;
  bool fixed_point = false;
  PidSettings angle[2];   // roll, pitch: deg -> deg/s (output_limit = rate set-point limit)
  PidSettings rate[3];    // roll, pitch, yaw: deg/s -> torque
  PidSettings single[2];  // roll, pitch: deg -> torque
  BetaflightStyleSettings betaflight[3];
};

struct AttitudeTarget {
  bool angle_mode = true;  // false: roll/pitch are rates
  float roll = 0.0f;       // deg (angle mode) or deg/s
  float pitch = 0.0f;
  float yaw_rate = 0.0f;  // deg/s
};

struct AttitudeMeasurement {
  float roll_deg = 0.0f;
  float pitch_deg = 0.0f;
  float rate_dps[3] = {0.0f, 0.0f, 0.0f};  // body rates p, q, r
  float throttle = 0.0f;                   // for throttle-dependent filtering
};

struct ControlFlags {
  bool allow_integration = true;
  bool mixer_saturated = false;
};

struct TorqueCommand {
  float roll = 0.0f, pitch = 0.0f, yaw = 0.0f;  // normalised, mixer input
};

// Per-axis terms of the last update (outer loop first, then the loop feeding the mixer).
struct AxisTerms {
  float angle_p = 0.0f, angle_i = 0.0f, angle_d = 0.0f, angle_brake = 0.0f;
  float selective_factor = 1.0f;
  float rate_setpoint = 0.0f;  // deg/s
  float p = 0.0f, i = 0.0f, d = 0.0f, ff = 0.0f, brake = 0.0f;
  float output = 0.0f;  // torque
};

inline constexpr float kFixedTorqueScale = 1000.0f;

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
  TorqueCommand run(PidBank<T>& bank, float inv_torque_scale, const AttitudeTarget& target,
                    const AttitudeMeasurement& m, const ControlFlags& flags);

  AttitudeControllerSettings s_;
  PidBank<float> float_bank_;
  PidBank<Q16> fixed_bank_;
  BetaflightStylePid betaflight_[3];
  AxisTerms terms_[3];
};

}  // namespace swiftlet
