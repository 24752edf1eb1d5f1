// Quad mixer: throttle and normalised roll/pitch/yaw torque commands -> four motor commands.
//
// Body frame: x forward, y right, z down (FRD). Positive roll = right side down, positive
// pitch = nose up, positive yaw = nose right (clockwise seen from above). Motors are numbered
// from 1 as on the frame; index 0..3 in code.
//
//   Quad-X (default)                        Quad-+
//
//               front                                 front
//      M4 (CW)         M1 (CCW)                      M1 (CCW)
//            \         /                                 |
//             +-------+                     M4 (CW) ------+------ M2 (CW)
//            /         \                                  |
//      M3 (CCW)        M2 (CW)                       M3 (CCW)
//
//   Seen from above; x to the front, y to the right, z down into the page.
//
// A motor at (x, y) lifting T gives roll torque -y T and pitch torque +x T (r x F with F up,
// i.e. along -z). A propeller's drag torque turns the frame against the propeller, so a
// counter-clockwise (CCW, seen from above) propeller yaws the frame clockwise: +yaw.
//
// Motor command = throttle + roll_i * roll + pitch_i * pitch + yaw_i * yaw, with the factors
// below (unit magnitude, so a torque command of 1 is a full-range differential).
//
// Desaturation (keeps attitude authority at low and high throttle):
// 1. If the roll/pitch spread between motors exceeds the usable range (1 - idle), roll and
//    pitch are scaled down together; yaw then gets what range is left (yaw has lowest priority).
// 2. The throttle is shifted so that every motor stays inside [idle, 1]: at low stick it is
//    raised just enough for the differential ("air mode"), at full stick lowered.
// Either step reports `saturated`, which pauses integrator growth in the rate loop.
#pragma once

#include <cstdint>

#include "swiftlet/hal/motor_outputs.h"

namespace swiftlet {

enum class MixerGeometry : std::uint8_t { kQuadX = 0, kQuadPlus = 1 };

struct MotorFactors {
  float roll;
  float pitch;
  float yaw;
};

struct MixerSettings {
  MixerGeometry geometry = MixerGeometry::kQuadX;
  float idle = 0.05f;    // lowest command of a spinning motor when armed, [0, 0.5)
  bool air_mode = true;  // false: at zero throttle the differential is not lifted above idle
};

struct MixerInput {
  float throttle = 0.0f;  // collective, [0, 1]
  float roll = 0.0f;      // torque commands, nominally [-1, 1]
  float pitch = 0.0f;
  float yaw = 0.0f;
};

struct MixerResult {
  MotorOutputs motors;
  bool saturated = false;       // the request could not be delivered as asked
  float attitude_scale = 1.0f;  // roll/pitch scale applied by step 1 (1 = none)
  float yaw_scale = 1.0f;
  float throttle = 0.0f;  // collective actually used after the shift
};

const MotorFactors* motor_factors(MixerGeometry geometry);  // four entries, M1..M4

class Mixer {
 public:
  void configure(const MixerSettings& s);
  // Armed mixing; use MotorOutputs::stopped() when disarmed.
  MixerResult mix(const MixerInput& in) const;

 private:
  MixerSettings s_;
  const MotorFactors* factors_ = nullptr;
};

}  // namespace swiftlet
