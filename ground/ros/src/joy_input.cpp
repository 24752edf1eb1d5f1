#include "swiftlet/ros/joy_input.h"

#include <cmath>

namespace swiftlet::ros_frontend {

JoyReading read_joy(const std::vector<float>& axes, const std::vector<int>& buttons, bool arm) {
  JoyReading r;
  if (axes.size() < 4) {
    r.error = "Joy needs 4 axes (roll, pitch, yaw, throttle), got " + std::to_string(axes.size());
    return r;
  }
  if (buttons.empty()) {
    r.error = "Joy needs button 0 (the deadman)";
    return r;
  }
  const char* names[] = {"roll", "pitch", "yaw", "throttle"};
  for (int i = 0; i < 4; ++i) {
    const float v = axes[static_cast<std::size_t>(i)];
    const float low = i == 3 ? 0.0f : -1.0f;
    if (!std::isfinite(v) || v < low || v > 1.0f) {
      r.error = std::string("Joy axis ") + std::to_string(i) + " (" + names[i] + ") outside " +
                (i == 3 ? "0…1" : "-1…1");
      return r;
    }
  }
  for (std::size_t i = 0; i < buttons.size() && i < 2; ++i) {
    if (buttons[i] != 0 && buttons[i] != 1) {
      r.error = "Joy button " + std::to_string(i) + " must be 0 or 1";
      return r;
    }
  }
  r.input.roll = axes[0];
  r.input.pitch = axes[1];
  r.input.yaw = axes[2];
  r.input.throttle = axes[3];
  r.input.deadman = buttons[0] == 1;
  r.input.mode = buttons.size() > 1 && buttons[1] == 1 ? FlightMode::kRate : FlightMode::kAngle;
  r.input.arm = arm;
  return r;
}

}  // namespace swiftlet::ros_frontend
