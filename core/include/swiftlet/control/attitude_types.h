// The attitude controller's plain inputs and outputs: what it is asked for, what it measures,
// what it commands and the per-axis terms it reports. Apart from the controller (and its PID
// templates) so that telemetry, the link and the ground include these without the control code.
#pragma once

#include <cstdint>

namespace swiftlet {

enum class ControlStructure : std::uint8_t { kCascade = 0, kSingleLoop = 1 };
// The parameter ctl.law: classical and hybrid are the PID with and without the paper's selective
// derivative and feedforward braking (their PidSettings); Betaflight-style swaps the rate loop.
enum class ControlLaw : std::uint8_t { kClassical = 0, kHybrid = 1, kBetaflightStyle = 2 };
inline bool uses_betaflight_rate_loop(ControlLaw law) {
  return law == ControlLaw::kBetaflightStyle;
}
enum Axis : int { kRoll = 0, kPitch = 1, kYaw = 2 };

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

}  // namespace swiftlet
