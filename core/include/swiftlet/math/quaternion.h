// Quaternion: unit attitude quaternion, w first, Hamilton product, rotating body -> world
// (v_world = q * v_body * q^-1).
#pragma once

#include "swiftlet/math/vec3.h"

namespace swiftlet {

struct Quaternion {
  float w = 1.0f;
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;

  static constexpr Quaternion identity() { return {}; }

  constexpr Quaternion operator*(const Quaternion& r) const {  // Hamilton product
    return {w * r.w - x * r.x - y * r.y - z * r.z, w * r.x + x * r.w + y * r.z - z * r.y,
            w * r.y - x * r.z + y * r.w + z * r.x, w * r.z + x * r.y - y * r.x + z * r.w};
  }
  constexpr Quaternion operator+(const Quaternion& r) const {
    return {w + r.w, x + r.x, y + r.y, z + r.z};
  }
  constexpr Quaternion operator*(float s) const { return {w * s, x * s, y * s, z * s}; }
  constexpr bool operator==(const Quaternion&) const = default;
};

constexpr Quaternion conjugate(const Quaternion& q) { return {q.w, -q.x, -q.y, -q.z}; }

constexpr float norm_squared(const Quaternion& q) {
  return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
}

// Unit quaternion with one inverse square root; a zero quaternion becomes identity.
constexpr Quaternion normalized(const Quaternion& q) {
  const float n2 = norm_squared(q);
  return n2 > 0.0f ? q * inverse_sqrt(n2) : Quaternion::identity();
}

// Rotates a body-frame vector into the world frame.
constexpr Vec3 rotate(const Quaternion& q, const Vec3& v_body) {
  // v' = v + 2w(u x v) + 2 u x (u x v), u = vector part: 2 cross products, no full q*v*q^-1.
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = cross(u, v_body) * 2.0f;
  return v_body + t * q.w + cross(u, t);
}

// Rotates a world-frame vector into the body frame.
constexpr Vec3 rotate_inverse(const Quaternion& q, const Vec3& v_world) {
  return rotate(conjugate(q), v_world);
}

// The body z axis expressed in the world frame (third column of the rotation matrix): cheaper
// than rotate(q, {0, 0, 1}) where only thrust direction is needed.
constexpr Vec3 body_z_in_world(const Quaternion& q) {
  return {2.0f * (q.x * q.z + q.w * q.y), 2.0f * (q.y * q.z - q.w * q.x),
          1.0f - 2.0f * (q.x * q.x + q.y * q.y)};
}

// Rotation of `angle_rad` about a unit axis.
Quaternion from_axis_angle(const Vec3& unit_axis, float angle_rad);

// Angle between the body z axis and the world z axis, in radians, [0, pi]. The arming check
// uses it as "tilt".
float tilt_angle(const Quaternion& q);

}  // namespace swiftlet
