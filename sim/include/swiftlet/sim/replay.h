// Open-loop replay: a motor-command time series (e.g. from a flight log) through the physics,
// for checking the model against real flights and for system identification.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "swiftlet/sim/quad_model.h"

namespace swiftlet::sim {

struct MotorSample {
  double t = 0.0;  // s, increasing
  MotorOutputs command;
};

// CSV with the header t,m1,m2,m3,m4 (commands 0..1). Throws std::runtime_error naming the file
// and line for a missing header, a short row, a non-number, a command outside [0, 1] or time
// that does not increase.
std::vector<MotorSample> load_motor_csv(const std::string& path);

// Steps the physics at `physics_hz` holding each command until the next sample's time, and
// writes one state row per input sample: t, position (NED), velocity, quaternion (w,x,y,z),
// body rates, rotor speeds. Returns the number of rows written.
std::size_t replay(const Vehicle& vehicle, const std::vector<MotorSample>& commands,
                   float physics_hz, const BodyState& initial, std::ostream& out);

}  // namespace swiftlet::sim
