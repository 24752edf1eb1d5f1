#include "swiftlet/flight/flight_controller.h"

#include "swiftlet/flight/controller_settings.h"
#include "swiftlet/math/angle.h"
#include "swiftlet/math/euler.h"
#include "swiftlet/math/scalar.h"

namespace swiftlet {

namespace {
constexpr float kInvGravity = 1.0f / kGravity;
// Estimator dt outside [0.25, 4] nominal periods is a timestamp glitch, not motion: clamp it.
constexpr float kMinDtFactor = 0.25f;
constexpr float kMaxDtFactor = 4.0f;
}  // namespace

FlightController::FlightController() : estimator_(estimators_) { apply_parameters(); }

FlightController::FlightController(AttitudeEstimator& estimator) : estimator_(estimator) {
  apply_parameters();
}

void FlightController::apply_parameters() {
  applied_version_ = params_.version();
  const float rate_hz = params_.get(ParamId::kCtlRateHz);
  if (rate_hz != rate_hz_ || tick_ == 0) {
    rate_hz_ = rate_hz;
    nominal_dt_ = 1.0f / rate_hz;
    loop_stats_.configure(rate_hz, static_cast<std::uint32_t>(rate_hz));  // 1 s windows
  }
  // A bench test starts only from a change made while running, never from the values the
  // table holds at start-up (a stored mot.test_motor must not spin a motor at power-on).
  motor_test_requested_ = tick_ != 0;
  if (tick_ == 0 && params_.get_int(ParamId::kMotTestMotor) != 0)
    params_.set(ParamId::kMotTestMotor, 0.0f);
  controller_.configure(attitude_settings(params_));
  mixer_.configure(mixer_settings(params_));
  state_machine_.configure(flight_state_settings(params_));
  estimators_.configure(estimator_settings(params_));
  max_angle_ = params_.get(ParamId::kCtlMaxAngle);
  max_rate_ = params_.get(ParamId::kCtlMaxRate);
  max_yaw_rate_ = params_.get(ParamId::kCtlMaxYawRate);
  iterm_throttle_ = params_.get(ParamId::kCtlItermThrottle);
  min_loop_ratio_ = params_.get(ParamId::kArmMinLoopRatio);
}

float FlightController::estimator_dt(const ImuSample& imu) {
  float dt = nominal_dt_;
  if (last_imu_us_ != 0 && imu.timestamp_us > last_imu_us_) {
    dt = static_cast<float>(imu.timestamp_us - last_imu_us_) * 1.0e-6f;
    dt = clamp_of(dt, kMinDtFactor * nominal_dt_, kMaxDtFactor * nominal_dt_);
  }
  last_imu_us_ = imu.timestamp_us;
  return dt;
}

AttitudeTarget FlightController::target_for(const PilotCommand& command, float& throttle) const {
  AttitudeTarget t;
  if (state_machine_.state() == FlightState::kFailsafe) {
    throttle = state_machine_.failsafe_throttle();
    return t;  // level, no yaw rotation, angle mode
  }
  throttle = clamp_of(command.throttle, 0.0f, 1.0f);
  const float roll = clamp_of(command.roll, -1.0f, 1.0f);
  const float pitch = clamp_of(command.pitch, -1.0f, 1.0f);
  t.angle_mode = command.mode == FlightMode::kAngle;
  const float scale = t.angle_mode ? max_angle_ : max_rate_;
  t.roll = roll * scale;
  t.pitch = pitch * scale;
  t.yaw_rate = clamp_of(command.yaw, -1.0f, 1.0f) * max_yaw_rate_;
  return t;
}

// The tick's pipeline; each stage below is one function.
MotorOutputs FlightController::step(const ImuSample& imu, const PilotCommand& command,
                                    std::uint64_t now_us) {
  if (params_.version() != applied_version_) apply_parameters();
  record_timing(imu, now_us);
  ++tick_;
  const AttitudeEstimate estimate = update_estimate(imu);
  update_flight_state(imu, command, estimate, now_us);
  float throttle = 0.0f;
  const AttitudeTarget target = target_for(command, throttle);
  const MixerResult out =
      state_machine_.armed() ? fly(target, estimate, throttle, now_us) : on_the_ground(now_us);
  finish_motor_test();
  mixer_saturated_ = out.saturated;
  fill_telemetry(imu, command, estimate, target, throttle, out, now_us);
  return out.motors;
}

void FlightController::record_timing(const ImuSample& imu, std::uint64_t now_us) {
  loop_stats_.on_tick(now_us);
  if (imu.healthy && imu.measured) {
    const std::uint64_t age = now_us > imu.timestamp_us ? now_us - imu.timestamp_us : 0;
    loop_stats_.on_sample_age(age > 0xFFFFFFFFull ? 0xFFFFFFFFu : static_cast<std::uint32_t>(age));
  }
}

FlightController::AttitudeEstimate FlightController::update_estimate(const ImuSample& imu) {
  if (imu.healthy) {
    estimator_.update(imu, estimator_dt(imu));
  } else {
    ++imu_errors_;
  }
  AttitudeEstimate e;
  e.attitude = estimator_.attitude();
  e.tilt = roll_pitch_from_quaternion(e.attitude);
  e.rate_dps[0] = rad_to_deg(imu.gyro_rad_s.x);
  e.rate_dps[1] = rad_to_deg(imu.gyro_rad_s.y);
  e.rate_dps[2] = rad_to_deg(imu.gyro_rad_s.z);
  return e;
}

void FlightController::update_flight_state(const ImuSample& imu, const PilotCommand& command,
                                           const AttitudeEstimate& estimate, std::uint64_t now_us) {
  FlightStateInputs in;
  in.now_us = now_us;
  in.command = command;
  // Tilt only matters to the arming check: skip its acos while flying.
  in.tilt_deg = state_machine_.armed() ? 0.0f : rad_to_deg(tilt_angle(estimate.attitude));
  in.imu_healthy = imu.healthy;
  in.estimator_ready = estimator_.ready();
  in.loop_rate_ok = loop_stats_.rate_ok(min_loop_ratio_);
  // Magnitudes for the land detector, which only a failsafe descent consults (a tick that
  // enters failsafe starts it in its hold phase): not worked out on the other ticks.
  if (state_machine_.state() == FlightState::kFailsafe) {
    in.accel_g = norm(imu.accel_m_s2) * kInvGravity;
    in.gyro_dps = rad_to_deg(norm(imu.gyro_rad_s));
  }
  state_machine_.update(in);
}

MixerResult FlightController::fly(const AttitudeTarget& target, const AttitudeEstimate& estimate,
                                  float throttle, std::uint64_t now_us) {
  AttitudeMeasurement m;
  m.roll_deg = rad_to_deg(estimate.tilt.roll);
  m.pitch_deg = rad_to_deg(estimate.tilt.pitch);
  for (int a = 0; a < 3; ++a) m.rate_dps[a] = estimate.rate_dps[a];
  m.throttle = throttle;
  ControlFlags flags;
  flags.allow_integration = throttle >= iterm_throttle_;
  flags.mixer_saturated = mixer_saturated_;
  const TorqueCommand torque = controller_.update(target, m, flags);
  if (motor_test_.running()) motor_test_.request(0, 0.0f, 0.0f, now_us);  // arming ends a test
  return mixer_.mix({throttle, torque.roll, torque.pitch, torque.yaw});
}

MixerResult FlightController::on_the_ground(std::uint64_t now_us) {
  controller_.reset();  // integrators, filters and braking state start clean on every arm
  if (motor_test_requested_) {
    motor_test_.request(params_.get_int(ParamId::kMotTestMotor),
                        params_.get(ParamId::kMotTestThrottle), params_.get(ParamId::kMotTestTime),
                        now_us);
  }
  MixerResult out;
  out.motors = motor_test_.outputs(now_us, state_machine_.link_fresh());
  return out;
}

void FlightController::finish_motor_test() {
  motor_test_requested_ = false;
  if (motor_test_.take_finished() && params_.get_int(ParamId::kMotTestMotor) != 0) {
    params_.set(ParamId::kMotTestMotor, 0.0f);  // done: a later set starts a new spin
  }
}

void FlightController::fill_telemetry(const ImuSample& imu, const PilotCommand& command,
                                      const AttitudeEstimate& estimate,
                                      const AttitudeTarget& target, float throttle,
                                      const MixerResult& out, std::uint64_t now_us) {
  FlightTelemetry& t = telemetry_;
  t.timestamp_us = now_us;
  t.tick = tick_;
  t.state = state_machine_.state();
  t.failsafe_phase = state_machine_.failsafe_phase();
  t.arm_refusal = state_machine_.arm_refusal();
  t.last_disarm = state_machine_.last_disarm();
  t.mode = command.mode;
  t.link_fresh = state_machine_.link_fresh();
  t.imu_healthy = imu.healthy;
  t.estimator_ready = estimator_.ready();
  t.mixer_saturated = out.saturated;
  t.attitude = estimate.attitude;
  t.roll_deg = rad_to_deg(estimate.tilt.roll);
  t.pitch_deg = rad_to_deg(estimate.tilt.pitch);
  for (int a = 0; a < 3; ++a) {
    t.rate_dps[a] = estimate.rate_dps[a];
    t.axes[a] = controller_.terms(a);
  }
  t.accel_m_s2 = imu.accel_m_s2;
  t.target = target;
  t.throttle = throttle;
  t.motors = out.motors;
  t.loop = loop_stats_.timing();
  t.hover_throttle = state_machine_.hover_throttle_estimate();
  t.command_sequence = command.sequence;
  t.imu_errors = imu_errors_;
  t.param_version = params_.version();
}

}  // namespace swiftlet
