#include "swiftlet/math/vec3.h"

#include "swiftlet/math/reciprocal.h"

namespace swiftlet {

float norm(const Vec3& v) {
  const float n2 = norm_squared(v);
  return n2 > 0.0f ? n2 * inverse_sqrt(n2) : 0.0f;
}

Vec3 normalized(const Vec3& v) {
  const float n2 = norm_squared(v);
  if (n2 <= 0.0f) return v;
  return v * inverse_sqrt(n2);
}

}  // namespace swiftlet
