// MotorOutputs: four normalised motor commands, 0 = stopped, 1 = full. The port maps them to
// PWM duty, OneShot pulse width or a DShot throttle value; the simulator to rotor speed.
#pragma once

#include <array>

namespace swiftlet {

inline constexpr int kMotorCount = 4;

struct MotorOutputs {
  std::array<float, kMotorCount> command{};  // index 0..3 = motor M1..M4 (mixer.h diagram)

  static constexpr MotorOutputs stopped() { return {}; }
  constexpr bool operator==(const MotorOutputs&) const = default;
};

}  // namespace swiftlet
