// The controller's per-axis terms (AxisTerms) as named fields, in one order for every ground
// output: the telemetry JSON ("pid": one object per axis) and the flight log's columns
// (roll_angle_p ... yaw_torque). The angle loop's terms are in deg/s, the others in normalised
// torque; `selective` is the angle loop's S(e), 0 ... 1.
#pragma once

#include <array>

#include "swiftlet/control/attitude_types.h"

namespace swiftlet::ground {

inline constexpr std::array<const char*, 3> kAxisNames = {"roll", "pitch", "yaw"};
inline constexpr std::array<const char*, 11> kAxisTermNames = {
    "angle_p", "angle_i", "angle_d", "angle_brake", "selective", "p",
    "i",       "d",       "ff",      "brake",       "torque"};

inline std::array<float, kAxisTermNames.size()> axis_term_values(const AxisTerms& a) {
  return {a.angle_p, a.angle_i, a.angle_d, a.angle_brake, a.selective_factor, a.p, a.i,
          a.d,       a.ff,      a.brake,   a.output};
}

}  // namespace swiftlet::ground
