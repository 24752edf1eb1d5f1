// PilotCommand: what the ground station asks for, as the comms task hands it to the control
// task (through a TripleBuffer). Sticks are normalised; the controller scales them with the
// ctl.max_* parameters.
#pragma once

#include <cstdint>

namespace swiftlet {

enum class FlightMode : std::uint8_t {
  kAngle = 0,  // self-levelling: roll/pitch sticks are attitude set-points
  kRate = 1,   // acro: roll/pitch sticks are body-rate set-points
};

struct PilotCommand {
  float throttle = 0.0f;  // [0, 1]
  float roll = 0.0f;      // [-1, 1], right positive
  float pitch = 0.0f;     // [-1, 1], nose up positive
  float yaw = 0.0f;       // [-1, 1], nose right positive
  FlightMode mode = FlightMode::kAngle;
  // Level, not edge, like an RC arm switch: a lost packet cannot arm or disarm by itself.
  // Arming needs a rising edge (false -> true) while every arming check passes.
  bool arm = false;
  bool kill = false;              // disarm at once, from any state
  std::uint64_t received_us = 0;  // monotonic time the comms side accepted it (0 = never)
  std::uint32_t sequence = 0;
};

}  // namespace swiftlet
