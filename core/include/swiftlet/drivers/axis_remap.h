// AxisRemap: how a sensor is mounted on the frame. Body axis i (x forward, y right, z down)
// is sign[i] times sensor axis axis[i]. Only proper rotations (a signed permutation with
// determinant +1) are valid: a mirror image would turn the body frame left-handed.
#pragma once

#include <cstdint>

#include "swiftlet/math/vec3.h"

namespace swiftlet {

struct AxisRemap {
  std::uint8_t axis[3] = {0, 1, 2};
  std::int8_t sign[3] = {1, -1, -1};  // chip flat, component side up, its X forward
};

bool is_valid(const AxisRemap& r);
Vec3 apply(const AxisRemap& r, const Vec3& sensor);

}  // namespace swiftlet
