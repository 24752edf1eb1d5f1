// The ROS front-end's pilot input: a sensor_msgs/Joy's axes and buttons to the hub's PilotInput
// (docs/ros.md, "The Joy map"). Pure, so it is tested without a ROS master.
//
//   axes[0] roll      -1 … 1   (+ right)
//   axes[1] pitch     -1 … 1   (+ nose up, as a transmitter's right stick pulled back)
//   axes[2] yaw       -1 … 1   (+ clockwise seen from above)
//   axes[3] throttle   0 … 1
//   buttons[0] deadman: 1 while held (released: nothing is flown, or a disarm if arm is off)
//   buttons[1] mode: 1 rate, 0 angle (optional; angle when absent)
//
// A message with fewer axes or buttons, a value that is not finite or outside its range is
// refused with the reason, never clamped and never flown: a source that sends one is broken.
// The arm switch is not in the Joy message: the arm/disarm services set it.
#pragma once

#include <string>
#include <vector>

#include "swiftlet/ground/pilot_gate.h"

namespace swiftlet::ros_frontend {

struct JoyReading {
  ground::PilotInput input;
  std::string error;  // empty when the message is valid
  bool ok() const { return error.empty(); }
};

JoyReading read_joy(const std::vector<float>& axes, const std::vector<int>& buttons, bool arm);

}  // namespace swiftlet::ros_frontend
