// Attitude from one accelerometer (and magnetometer) sample: how both estimators start.
#pragma once

#include "swiftlet/math/quaternion.h"

namespace swiftlet {

// Body -> NED attitude from the specific force (level at rest reads (0, 0, -g)) and, when
// `use_mag`, the magnetic field (north = the field's horizontal direction; declination is the
// caller's business). Without a magnetometer yaw is 0. TRIAD: gravity is trusted fully, the
// magnetometer only fixes heading. A zero accelerometer gives identity.
Quaternion initial_attitude(const Vec3& accel, const Vec3& mag, bool use_mag);

// Quaternion of the rotation whose matrix has the rows r0, r1, r2 (Shepperd's method: the
// largest of the four candidates avoids dividing by a small number).
Quaternion quaternion_from_rows(const Vec3& r0, const Vec3& r1, const Vec3& r2);

}  // namespace swiftlet
