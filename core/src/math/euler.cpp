#include "swiftlet/math/euler.h"

#include <cmath>

namespace swiftlet {

Quaternion quaternion_from_euler(const EulerZyx& e) {
  const float cr = std::cos(0.5f * e.roll), sr = std::sin(0.5f * e.roll);
  const float cp = std::cos(0.5f * e.pitch), sp = std::sin(0.5f * e.pitch);
  const float cy = std::cos(0.5f * e.yaw), sy = std::sin(0.5f * e.yaw);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
          cr * cp * sy - sr * sp * cy};
}

EulerZyx euler_from_quaternion(const Quaternion& q) {
  EulerZyx e;
  e.roll = std::atan2(2.0f * (q.w * q.x + q.y * q.z), 1.0f - 2.0f * (q.x * q.x + q.y * q.y));
  float s = 2.0f * (q.w * q.y - q.z * q.x);
  s = s > 1.0f ? 1.0f : (s < -1.0f ? -1.0f : s);
  e.pitch = std::asin(s);
  e.yaw = std::atan2(2.0f * (q.w * q.z + q.x * q.y), 1.0f - 2.0f * (q.y * q.y + q.z * q.z));
  return e;
}

}  // namespace swiftlet
