#include "swiftlet/estimation/initial_attitude.h"

#include <cmath>

#include "swiftlet/math/euler.h"

namespace swiftlet {

Quaternion quaternion_from_rows(const Vec3& r0, const Vec3& r1, const Vec3& r2) {
  // Initialisation only: the divides here never run per sample.
  const float trace = r0.x + r1.y + r2.z;
  Quaternion q;
  if (trace > 0.0f) {
    const float s = 2.0f * std::sqrt(1.0f + trace);  // 4w
    q = {0.25f * s, (r2.y - r1.z) / s, (r0.z - r2.x) / s, (r1.x - r0.y) / s};
  } else if (r0.x > r1.y && r0.x > r2.z) {
    const float s = 2.0f * std::sqrt(1.0f + r0.x - r1.y - r2.z);  // 4x
    q = {(r2.y - r1.z) / s, 0.25f * s, (r0.y + r1.x) / s, (r0.z + r2.x) / s};
  } else if (r1.y > r2.z) {
    const float s = 2.0f * std::sqrt(1.0f + r1.y - r0.x - r2.z);  // 4y
    q = {(r0.z - r2.x) / s, (r0.y + r1.x) / s, 0.25f * s, (r1.z + r2.y) / s};
  } else {
    const float s = 2.0f * std::sqrt(1.0f + r2.z - r0.x - r1.y);  // 4z
    q = {(r1.x - r0.y) / s, (r0.z + r2.x) / s, (r1.z + r2.y) / s, 0.25f * s};
  }
  if (q.w < 0.0f) q = q * -1.0f;
  return normalized(q);
}

Quaternion initial_attitude(const Vec3& accel, const Vec3& mag, bool use_mag) {
  if (norm_squared(accel) <= 0.0f) return Quaternion::identity();
  const Vec3 down = normalized(-accel);  // world z (down) seen in the body frame
  if (use_mag) {
    const Vec3 east = cross(down, mag);
    if (norm_squared(east) > 1e-12f) {
      const Vec3 e = normalized(east);
      const Vec3 n = cross(e, down);
      // Rows of R (body -> world) are the world axes in body coordinates.
      return quaternion_from_rows(n, e, down);
    }
  }
  EulerZyx tilt;
  tilt.roll = std::atan2(down.y, down.z);
  tilt.pitch = std::atan2(-down.x, std::sqrt(down.y * down.y + down.z * down.z));
  return quaternion_from_euler(tilt);
}

}  // namespace swiftlet
