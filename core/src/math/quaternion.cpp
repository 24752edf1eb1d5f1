#include "swiftlet/math/quaternion.h"

#include <cmath>

#include "swiftlet/math/reciprocal.h"

namespace swiftlet {

Quaternion normalized(const Quaternion& q) {
  const float n2 = norm_squared(q);
  if (n2 <= 0.0f) return Quaternion::identity();
  return q * inverse_sqrt(n2);
}

Vec3 rotate(const Quaternion& q, const Vec3& v) {
  // v' = v + 2w(u x v) + 2 u x (u x v), u = vector part: 2 cross products, no full q*v*q^-1.
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = cross(u, v) * 2.0f;
  return v + t * q.w + cross(u, t);
}

Vec3 rotate_inverse(const Quaternion& q, const Vec3& v) { return rotate(conjugate(q), v); }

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
