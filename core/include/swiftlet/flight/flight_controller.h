// FlightController: the one object that turns an IMU sample and the newest pilot command into
// four motor commands:
//
//   IMU sample -> attitude estimate -> flight state (arming, failsafe) -> set-points
//              -> cascade (angle -> rate) -> mixer -> motor outputs
//
// It owns the parameter table and re-derives its components' settings when the table changes.
// It does not read hardware or clocks: the caller (FlightLoop, or a test) passes the sample,
// the command and the tick time. No heap, no OS calls; the same object runs on the ESP32-S3
// and in the simulator.
#pragma once

#include <cstdint>

#include "swiftlet/control/attitude_controller.h"
#include "swiftlet/control/mixer.h"
#include "swiftlet/estimation/attitude_estimator.h"
#include "swiftlet/estimation/estimator_bank.h"
#include "swiftlet/flight/flight_state.h"
#include "swiftlet/flight/flight_telemetry.h"
#include "swiftlet/flight/motor_test.h"
#include "swiftlet/flight/pilot_command.h"
#include "swiftlet/hal/imu_sample.h"
#include "swiftlet/hal/motor_outputs.h"
#include "swiftlet/math/euler.h"
#include "swiftlet/math/quaternion.h"
#include "swiftlet/params/parameters.h"
#include "swiftlet/timing/loop_stats.h"

namespace swiftlet {

class FlightController {
 public:
  // Flies its own estimators, chosen by est.kind (the firmware and the simulator).
  FlightController();
  // Flies an injected estimator instead (tests: a truth estimator); est.* parameters then
  // configure only the unused bank.
  explicit FlightController(AttitudeEstimator& estimator);
  // It may refer to its own estimator bank: never copied or moved.
  FlightController(const FlightController&) = delete;
  FlightController& operator=(const FlightController&) = delete;

  // One control tick. `now_us` is the tick's start on the monotonic clock.
  MotorOutputs step(const ImuSample& imu, const PilotCommand& command, std::uint64_t now_us);

  // Reports how long the last tick's work took (the caller owns the clock).
  void record_execution(std::uint32_t busy_us) { loop_stats_.on_execution(busy_us); }
  // What wakes the loop (the control task's WakeSupervisor), for the loop statistics.
  void set_wake_source(WakeSource s) { loop_stats_.set_wake_source(s); }

  ParameterTable& parameters() { return params_; }
  const ParameterTable& parameters() const { return params_; }

  const FlightTelemetry& telemetry() const { return telemetry_; }
  FlightState state() const { return state_machine_.state(); }
  const FlightStateMachine& state_machine() const { return state_machine_; }
  const LoopStats& loop_stats() const { return loop_stats_; }
  const EstimatorBank& estimators() const { return estimators_; }

 private:
  // This tick's attitude and body rates, as the controller and telemetry use them.
  struct AttitudeEstimate {
    Quaternion attitude;
    RollPitch tilt;  // yaw is not needed: the yaw loop holds a rate
    float rate_dps[3] = {0.0f, 0.0f, 0.0f};
  };

  // The stages of step(), in order.
  void apply_parameters();
  void record_timing(const ImuSample& imu, std::uint64_t now_us);
  AttitudeEstimate update_estimate(const ImuSample& imu);
  float estimator_dt(const ImuSample& imu);
  void update_flight_state(const ImuSample& imu, const PilotCommand& command,
                           const AttitudeEstimate& estimate, std::uint64_t now_us);
  AttitudeTarget target_for(const PilotCommand& command, float& throttle) const;
  MixerResult fly(const AttitudeTarget& target, const AttitudeEstimate& estimate, float throttle,
                  std::uint64_t now_us);
  MixerResult on_the_ground(std::uint64_t now_us);  // stopped, or the bench motor test
  void finish_motor_test();
  void fill_telemetry(const ImuSample& imu, const PilotCommand& command,
                      const AttitudeEstimate& estimate, const AttitudeTarget& target,
                      float throttle, const MixerResult& out, std::uint64_t now_us);

  EstimatorBank estimators_;
  AttitudeEstimator& estimator_;
  ParameterTable params_;
  std::uint32_t applied_version_ = 0;
  AttitudeController controller_;
  Mixer mixer_;
  FlightStateMachine state_machine_;
  LoopStats loop_stats_;
  MotorTest motor_test_;
  bool motor_test_requested_ = false;  // mot.test_* changed: start or stop on the next tick

  float rate_hz_ = 400.0f;
  float nominal_dt_ = 0.0025f;
  float max_angle_ = 30.0f, max_rate_ = 360.0f, max_yaw_rate_ = 180.0f;
  float iterm_throttle_ = 0.15f;
  float min_loop_ratio_ = 0.95f;
  std::uint64_t last_imu_us_ = 0;
  bool mixer_saturated_ = false;
  std::uint32_t imu_errors_ = 0;
  std::uint32_t tick_ = 0;
  FlightTelemetry telemetry_;
};

}  // namespace swiftlet
