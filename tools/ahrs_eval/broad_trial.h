// BroadTrial: one BROAD trial (Laidig, Caruso, Cereatti, Seel, Data 6(7), 2021; CC BY 4.0) as
// converted to CSV in ../shared/data/broad: IMU samples, optical reference and the movement
// mask used for scoring.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "swiftlet/math/vec3.h"

namespace swiftlet::ahrs {

struct ReferenceQuaternion {
  double w = 1, x = 0, y = 0, z = 0;  // IMU frame relative to East-North-Up
};

struct BroadSample {
  double t = 0.0;                // s
  Vec3 gyro;                     // rad/s, IMU frame
  Vec3 accel;                    // m/s^2 (specific force), IMU frame
  Vec3 mag;                      // uT, IMU frame
  bool imu_valid = true;         // false: a NaN in gyro/accel/mag; the row is not fed to filters
  bool reference_valid = false;  // optical markers tracked
  ReferenceQuaternion reference;
  bool movement = false;  // scored
};

struct BroadTrial {
  std::string name;
  double sample_rate_hz = 0.0;
  std::vector<BroadSample> samples;
  std::size_t invalid_imu_rows = 0;  // rows with NaN sensor values, kept but not fed to filters
};

struct LoadResult {
  bool ok = false;
  std::string error;  // what is wrong and where (file:line), when !ok
  BroadTrial trial;
};

// Reads the CSV. Errors (clear message, nothing returned): unreadable file, missing header,
// a missing column, a row with the wrong field count or an unparsable number, no samples.
// Skipped as documented: NaN sensor values (imu_valid = false, counted), NaN reference (not
// scored). The rate comes from the comment line's `sampling_rate_hz=`, else from the median
// spacing of `t`.
LoadResult load_broad_csv(const std::string& path);

}  // namespace swiftlet::ahrs
