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

Quaternion quaternion_from_euler(const EulerZyx& e);

// Pitch is clamped to +-pi/2 at the gimbal-lock singularity (asin argument clamped to [-1, 1]).
EulerZyx euler_from_quaternion(const Quaternion& q);

}  // namespace swiftlet
