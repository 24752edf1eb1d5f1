#include "swiftlet/math/vec3.h"

#include <cmath>

namespace swiftlet {

float norm(const Vec3& v) { return std::sqrt(norm_squared(v)); }

Vec3 normalized(const Vec3& v) {
  const float n2 = norm_squared(v);
  if (n2 <= 0.0f) return v;
  return v * (1.0f / std::sqrt(n2));
}

}  // namespace swiftlet
