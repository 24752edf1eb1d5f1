// Euler angles in the aerospace ZYX (yaw-pitch-roll) sequence, body frame x forward, y right,
// z down. q = Rz(yaw) * Ry(pitch) * Rx(roll).
#pragma once

#include "swiftlet/math/quaternion.h"

namespace swiftlet {

struct EulerZyx {
  float roll = 0.0f;   // rad, about body x, right side down positive
  float pitch = 0.0f;  // rad, about body y, nose up positive
  float yaw = 0.0f;    // rad, about world z (down), nose right positive
};

struct RollPitch {
  float roll = 0.0f;   // rad, as EulerZyx
  float pitch = 0.0f;  // rad
};

Quaternion quaternion_from_euler(const EulerZyx& e);

// Roll and pitch alone, as euler_from_quaternion gives them: what the angle loop reads each
// tick, without the yaw's arctangent.
RollPitch roll_pitch_from_quaternion(const Quaternion& q);

// Pitch is clamped to +-pi/2 at the gimbal-lock singularity (sin p clamped to [-1, 1]). No
// divide, square root or library call (math/arctangent.h).
EulerZyx euler_from_quaternion(const Quaternion& q);

}  // namespace swiftlet
