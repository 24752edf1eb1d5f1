#include "swiftlet/math/quaternion.h"

#include <cmath>

namespace swiftlet {

Quaternion from_axis_angle(const Vec3& axis, float angle_rad) {
  const float half = 0.5f * angle_rad;
  const float s = std::sin(half);
  return {std::cos(half), axis.x * s, axis.y * s, axis.z * s};
}

float tilt_angle(const Quaternion& q) {
  // World z of the body z axis = R(2,2) = 1 - 2(x^2 + y^2).
  float c = 1.0f - 2.0f * (q.x * q.x + q.y * q.y);
  c = c > 1.0f ? 1.0f : (c < -1.0f ? -1.0f : c);
  return std::acos(c);
}

}  // namespace swiftlet
