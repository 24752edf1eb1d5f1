// Shared benchmark workloads: an armed FlightController flying the toy plant, and the PID and
// mixer fed with realistic inputs. Used by the Google Benchmark harness and the callgrind probe
// so both measure the same thing.
#pragma once

#include <cmath>
#include <vector>

#include "swiftlet/control/mixer.h"
#include "swiftlet/control/pid.h"
#include "swiftlet/flight/controller_settings.h"
#include "swiftlet/flight/flight_controller.h"
#include "swiftlet/testing/toy_rotor_plant.h"
#include "swiftlet/testing/truth_estimator.h"

namespace swiftlet::bench {

// An armed, hovering vehicle; step() runs one full control tick (estimator stub, state
// machine, cascade, mixer) and advances the plant.
class ControlStepWorkload {
 public:
  explicit ControlStepWorkload(bool fixed_point = false) {
    fc_.parameters().set(ParamId::kCtlFixedPoint, fixed_point ? 1.0f : 0.0f);
    for (int i = 0; i < 500; ++i) advance(i > 440, i > 460 ? 0.5f : 0.0f);
  }
  MotorOutputs step() { return advance(true, 0.5f); }
  bool armed() const { return fc_.state() == FlightState::kArmed; }

 private:
  MotorOutputs advance(bool arm, float throttle) {
    now_ += 2500;
    cmd_.received_us = now_;
    cmd_.arm = arm;
    cmd_.throttle = throttle;
    cmd_.roll = 0.2f * std::sin(static_cast<float>(now_) * 2e-6f);
    estimator_.set_attitude(plant_.attitude);
    const MotorOutputs out = fc_.step(plant_.sample(now_), cmd_, now_);
    plant_.step(out, 0.0025f);
    return out;
  }

  testing::TruthEstimator estimator_;
  testing::ToyRotorPlant plant_;
  FlightController fc_{estimator_};
  PilotCommand cmd_;
  std::uint64_t now_ = 1000;
};

// The hybrid angle-loop PID as the flight core configures it by default.
inline PidSettings default_hybrid_roll() {
  return attitude_settings(ParameterTable{}).angle[kRoll];
}

// A recorded-style input sequence (1 s at 400 Hz) for the PID alone.
inline std::vector<PidInput<float>> pid_inputs() {
  std::vector<PidInput<float>> v;
  float y = 0.0f;
  for (int i = 0; i < 400; ++i) {
    const float t = static_cast<float>(i) * 0.0025f;
    const float rate = 50.0f * std::sin(6.0f * t);
    y += rate * 0.0025f;
    PidInput<float> in;
    in.setpoint = i < 200 ? 15.0f : -10.0f;
    in.measurement = y;
    in.measurement_rate = rate;
    in.has_measurement_rate = true;
    v.push_back(in);
  }
  return v;
}

inline std::vector<PidInput<Q16>> to_fixed(const std::vector<PidInput<float>>& in) {
  std::vector<PidInput<Q16>> v;
  for (const PidInput<float>& f : in) {
    PidInput<Q16> q;
    q.setpoint = Q16(f.setpoint);
    q.measurement = Q16(f.measurement);
    q.measurement_rate = Q16(f.measurement_rate);
    q.has_measurement_rate = true;
    v.push_back(q);
  }
  return v;
}

}  // namespace swiftlet::bench
