// Vec3: a plain three-component float vector (body or world frame, units at the call site).
#pragma once

#include "swiftlet/math/reciprocal.h"

namespace swiftlet {

struct Vec3 {
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;

  constexpr Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3 operator-() const { return {-x, -y, -z}; }
  constexpr Vec3 operator*(float s) const { return {x * s, y * s, z * s}; }
  constexpr Vec3& operator+=(const Vec3& o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  constexpr Vec3& operator-=(const Vec3& o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  constexpr Vec3& operator*=(float s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
  constexpr bool operator==(const Vec3&) const = default;
};

constexpr Vec3 operator*(float s, const Vec3& v) { return v * s; }

constexpr float dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

constexpr float norm_squared(const Vec3& v) { return dot(v, v); }

// Euclidean norm, by one inverse_sqrt (math/reciprocal.h): no square root. Inline, as the
// normalisations below, because the estimators call them every step.
constexpr float norm(const Vec3& v) { return square_root(norm_squared(v)); }

// v scaled to unit length; the zero vector is returned unchanged (there is no direction to keep).
constexpr Vec3 normalized(const Vec3& v) {
  const float n2 = norm_squared(v);
  return n2 > 0.0f ? v * inverse_sqrt(n2) : v;
}

}  // namespace swiftlet
