// Shared benchmark workloads: an armed FlightController replaying a recorded closed-loop
// flight, and the PID and mixer fed with realistic inputs. Used by the Google Benchmark harness
// and the callgrind probe so both measure the same thing.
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

// Records 4 s of a hovering, manoeuvring flight of the toy plant, then replays the IMU samples
// and commands into an armed FlightController: step() is one full control tick (estimator,
// state machine, cascade, mixer, telemetry) and nothing else. `real_estimator` flies the
// controller's own estimator (est.kind); otherwise a truth stub isolates the control part.
class ControlStepWorkload {
 public:
  static constexpr std::uint64_t kTickUs = 2500;

  explicit ControlStepWorkload(bool fixed_point = false, bool real_estimator = true)
      : fc_(real_estimator ? own_ : injected_) {
    fc_.parameters().set(ParamId::kCtlFixedPoint, fixed_point ? 1.0f : 0.0f);
    testing::ToyRotorPlant plant;
    PilotCommand cmd;
    for (int i = 0; i < 2100; ++i) {
      now_ += kTickUs;
      cmd.received_us = now_;
      cmd.arm = i > 440;
      cmd.throttle = i > 460 ? 0.5f : 0.0f;
      cmd.roll = 0.3f * std::sin(static_cast<float>(i) * 0.01f);
      cmd.pitch = 0.2f * std::cos(static_cast<float>(i) * 0.013f);
      estimator_.set_attitude(plant.attitude);
      const ImuSample sample = plant.sample(now_);
      if (i >= 500) recorded_.push_back({sample, cmd, plant.attitude});
      plant.step(fc_.step(sample, cmd, now_), 0.0025f);
    }
  }

  MotorOutputs step() {
    const Tick& t = recorded_[next_];
    next_ = next_ + 1 == recorded_.size() ? 0 : next_ + 1;
    now_ += kTickUs;  // time keeps moving forward across replays
    ImuSample sample = t.sample;
    sample.timestamp_us = now_;
    PilotCommand cmd = t.command;
    cmd.received_us = now_;
    estimator_.set_attitude(t.attitude);
    return fc_.step(sample, cmd, now_);
  }
  bool armed() const { return fc_.state() == FlightState::kArmed; }

 private:
  struct Tick {
    ImuSample sample;
    PilotCommand command;
    Quaternion attitude;
  };
  testing::TruthEstimator estimator_;
  FlightController own_;                   // flies its EstimatorBank
  FlightController injected_{estimator_};  // flies the truth stub
  FlightController& fc_;
  std::vector<Tick> recorded_;
  std::size_t next_ = 0;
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

// 1 s of moving 9-axis IMU samples at 400 Hz (rotation, vibration, linear acceleration).
inline std::vector<ImuSample> imu_samples() {
  std::vector<ImuSample> v;
  testing::ToyRotorPlant plant;
  for (int i = 0; i < 400; ++i) {
    const float t = static_cast<float>(i) * 0.0025f;
    plant.rate_rad_s = {0.8f * std::sin(3.0f * t), 0.5f * std::cos(2.0f * t), 0.3f};
    plant.step(MotorOutputs::stopped(), 0.0025f);
    ImuSample s = plant.sample(static_cast<std::uint64_t>(i) * 2500);
    s.accel_m_s2 += Vec3{1.5f * std::sin(700.0f * t), -1.0f * std::sin(650.0f * t), 0.5f};
    s.mag_ut = rotate_inverse(plant.attitude, Vec3{20.0f, 0.0f, 45.0f});
    s.has_mag = true;
    v.push_back(s);
  }
  return v;
}

inline std::vector<PidInput<Q16>> to_fixed(const std::vector<PidInput<float>>& in) {
  std::vector<PidInput<Q16>> v;
  for (const PidInput<float>& f : in) v.push_back(convert_input<Q16>(f));
  return v;
}

}  // namespace swiftlet::bench
