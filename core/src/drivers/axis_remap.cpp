#include "swiftlet/drivers/axis_remap.h"

namespace swiftlet {

bool is_valid(const AxisRemap& r) {
  bool used[3] = {false, false, false};
  for (int i = 0; i < 3; ++i) {
    if (r.axis[i] > 2 || used[r.axis[i]] || (r.sign[i] != 1 && r.sign[i] != -1)) return false;
    used[r.axis[i]] = true;
  }
  // Determinant of the signed permutation matrix: the permutation's parity times the signs.
  const bool odd = (r.axis[0] == 0 && r.axis[1] == 2) || (r.axis[0] == 1 && r.axis[1] == 0) ||
                   (r.axis[0] == 2 && r.axis[1] == 1);
  return (odd ? -1 : 1) * r.sign[0] * r.sign[1] * r.sign[2] == 1;
}

Vec3 apply(const AxisRemap& r, const Vec3& sensor) {
  const float v[3] = {sensor.x, sensor.y, sensor.z};
  return {r.sign[0] * v[r.axis[0]], r.sign[1] * v[r.axis[1]], r.sign[2] * v[r.axis[2]]};
}

}  // namespace swiftlet
