// ScriptedPilot: flies a Simulation the way a test pilot would: throttle down and arm, take
// off, then hold an altitude with the throttle stick (PD on the true altitude, as a pilot does
// by eye), while the caller sets the attitude sticks. Used by tests, benchmarks and
// experiments so that they all fly the same way.
#pragma once

#include <algorithm>
#include <functional>

#include "swiftlet/sim/simulation.h"

namespace swiftlet::sim {

class ScriptedPilot {
 public:
  explicit ScriptedPilot(Simulation& sim) : sim_(sim) {}

  float altitude = 1.5f;  // m above the ground
  PilotCommand cmd;       // sticks other than throttle are the caller's

  // Throttle down, arm switch off for the loop-rate window, then on.
  void arm() {
    cmd.arm = false;
    cmd.throttle = 0.0f;
    sim_.set_pilot(cmd);
    sim_.run(1.2);
    cmd.arm = true;
    sim_.set_pilot(cmd);
    sim_.run(0.05);
  }

  void fly(double seconds, const std::function<void()>& each_tick = {}) {
    const auto n = static_cast<long>(seconds * static_cast<double>(sim_.control_rate_hz()) + 0.5);
    for (long i = 0; i < n; ++i) {
      cmd.throttle = altitude_hold_throttle();
      sim_.set_pilot(cmd);
      sim_.tick();
      if (each_tick) each_tick();
    }
  }

 private:
  float altitude_hold_throttle() const {
    const BodyState& s = sim_.model().state();
    const float idle = sim_.controller().parameters().get(ParamId::kMixIdle);
    const float hover_command = sim_.model().hover_omega() / sim_.model().vehicle().omega_max;
    const float hover_stick = (hover_command - idle) / (1.0f - idle);
    // NED: z is down, so altitude error = z + altitude.
    return std::clamp(hover_stick + 0.3f * (s.position.z + altitude) + 0.2f * s.velocity.z, 0.0f,
                      1.0f);
  }

  Simulation& sim_;
};

}  // namespace swiftlet::sim
