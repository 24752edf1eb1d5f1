// Feedforward braking of the hybrid PID (seed paper, eq. 1):
//
//   u_b = -k_b * |de/dt| * sign(e)   while the error converges (e > 0, de/dt < 0 or
//                                     e < 0, de/dt > 0)
//
// applied once per convergence event, as a pulse of `pulse_ticks` control ticks. It opposes the
// closing speed so the vehicle does not overshoot the set-point.
//
// State machine (one per axis):
//
//   READY  --converging-->  FIRING (pulse_ticks ticks, u_b as above)  --pulse done-->  SPENT
//   FIRING --convergence ends (de/dt = 0 or error grows)--> SPENT (pulse cut short)
//   SPENT / FIRING --error grows again (e * de/dt > 0) or sign(e) differs from the sign it
//                    fired on--> READY (re-armed; may fire again on the same tick)
//
// `min_rate` (error units per second) is a noise threshold: |de/dt| at or below it counts as
// neither converging nor growing. 0 follows the paper exactly.
#pragma once

#include <cstdint>

#include "swiftlet/math/scalar.h"

namespace swiftlet {

struct BrakeSettings {
  float gain = 0.0f;              // k_b, output units per (error unit / s); 0 disables braking
  std::uint16_t pulse_ticks = 1;  // pulse length in control ticks (>= 1)
  float min_rate = 0.0f;          // error units / s
};

enum class BrakeState : std::uint8_t { kReady, kFiring, kSpent };

template <typename T>
class FeedforwardBrake {
 public:
  // `sample_rate_hz` converts between the per-tick error change the PID supplies and de/dt.
  void configure(const BrakeSettings& s, float sample_rate_hz) {
    gain_per_tick_ = T(s.gain * sample_rate_hz);
    min_change_ = T(s.min_rate / sample_rate_hz);
    pulse_ticks_ = s.pulse_ticks == 0 ? 1 : s.pulse_ticks;
    enabled_ = s.gain != 0.0f;
    if (!enabled_) reset();
  }

  void reset() {
    state_ = BrakeState::kReady;
    ticks_left_ = 0;
    fired_sign_ = 0;
  }

  // error: e this tick; error_change: de over the last tick (de/dt * dt). Returns u_b.
  T update(T error, T error_change) {
    if (!enabled_) return T(0.0f);
    const int sign_e = sign_int(error);
    const bool moving = abs_of(error_change) > min_change_;
    const int sign_de = moving ? sign_int(error_change) : 0;
    const bool converging = sign_e != 0 && sign_de == -sign_e;
    const bool growing = sign_e != 0 && sign_de == sign_e;

    if (state_ != BrakeState::kReady && (growing || sign_e != fired_sign_)) {
      state_ = BrakeState::kReady;
    }
    if (state_ == BrakeState::kFiring && !converging) state_ = BrakeState::kSpent;
    if (state_ == BrakeState::kReady && converging) {
      state_ = BrakeState::kFiring;
      ticks_left_ = pulse_ticks_;
      fired_sign_ = sign_e;
      ++events_;
    }
    if (state_ != BrakeState::kFiring) return T(0.0f);
    if (--ticks_left_ == 0) state_ = BrakeState::kSpent;
    const T magnitude = gain_per_tick_ * abs_of(error_change);
    return sign_e > 0 ? -magnitude : magnitude;
  }

  BrakeState state() const { return state_; }
  std::uint32_t events() const { return events_; }  // convergence events braked so far

 private:
  T gain_per_tick_ = T(0.0f);
  T min_change_ = T(0.0f);
  std::uint16_t pulse_ticks_ = 1;
  std::uint16_t ticks_left_ = 0;
  bool enabled_ = false;
  BrakeState state_ = BrakeState::kReady;
  int fired_sign_ = 0;
  std::uint32_t events_ = 0;
};

}  // namespace swiftlet
