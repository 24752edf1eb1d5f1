#include "swiftlet/math/euler.h"

#include <cmath>

#include "swiftlet/math/arctangent.h"
#include "swiftlet/math/reciprocal.h"

namespace swiftlet {

Quaternion quaternion_from_euler(const EulerZyx& e) {
  const float cr = std::cos(0.5f * e.roll), sr = std::sin(0.5f * e.roll);
  const float cp = std::cos(0.5f * e.pitch), sp = std::sin(0.5f * e.pitch);
  const float cy = std::cos(0.5f * e.yaw), sy = std::sin(0.5f * e.yaw);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
          cr * cp * sy - sr * sp * cy};
}

RollPitch roll_pitch_from_quaternion(const Quaternion& q) {
  // Third row of the rotation matrix: (-sin p, sin r cos p, cos r cos p).
  const float r32 = 2.0f * (q.w * q.x + q.y * q.z);
  const float r33 = 1.0f - 2.0f * (q.x * q.x + q.y * q.y);
  float s = 2.0f * (q.w * q.y - q.z * q.x);
  s = s > 1.0f ? 1.0f : (s < -1.0f ? -1.0f : s);
  // pitch = asin(s) = atan2(s, cos p), cos p = |(r32, r33)|: better conditioned than asin near
  // +-90 deg, and no square root.
  const float c2 = r32 * r32 + r33 * r33;
  return {arctangent2(r32, r33), arctangent2(s, square_root(c2))};
}

EulerZyx euler_from_quaternion(const Quaternion& q) {
  const RollPitch rp = roll_pitch_from_quaternion(q);
  return {rp.roll, rp.pitch,
          arctangent2(2.0f * (q.w * q.z + q.x * q.y), 1.0f - 2.0f * (q.y * q.y + q.z * q.z))};
}

}  // namespace swiftlet
