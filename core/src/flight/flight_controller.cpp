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

MotorOutputs FlightController::step(const ImuSample& imu, const PilotCommand& command,
                                    std::uint64_t now_us) {
  if (params_.version() != applied_version_) apply_parameters();
  loop_stats_.on_tick(now_us);
  if (imu.healthy && imu.measured) {
    const std::uint64_t age = now_us > imu.timestamp_us ? now_us - imu.timestamp_us : 0;
    loop_stats_.on_sample_age(age > 0xFFFFFFFFull ? 0xFFFFFFFFu : static_cast<std::uint32_t>(age));
  }
  ++tick_;

  if (imu.healthy) {
    estimator_.update(imu, estimator_dt(imu));
  } else {
    ++imu_errors_;
  }
  const Quaternion q = estimator_.attitude();
  const EulerZyx euler = euler_from_quaternion(q);
  const float rates[3] = {rad_to_deg(imu.gyro_rad_s.x), rad_to_deg(imu.gyro_rad_s.y),
                          rad_to_deg(imu.gyro_rad_s.z)};

  FlightStateInputs in;
  in.now_us = now_us;
  in.command = command;
  // Tilt only matters to the arming check: skip its acos while flying.
  in.tilt_deg = state_machine_.armed() ? 0.0f : rad_to_deg(tilt_angle(q));
  in.imu_healthy = imu.healthy;
  in.estimator_ready = estimator_.ready();
  in.loop_rate_ok = loop_stats_.rate_ok(min_loop_ratio_);
  // Magnitudes for the land detector: two square roots per tick, the only ones outside the
  // estimator.
  in.accel_g = norm(imu.accel_m_s2) * kInvGravity;
  in.gyro_dps = rad_to_deg(norm(imu.gyro_rad_s));
  state_machine_.update(in);

  float throttle = 0.0f;
  const AttitudeTarget target = target_for(command, throttle);
  MotorOutputs motors = MotorOutputs::stopped();
  bool saturated = false;
  if (state_machine_.armed()) {
    AttitudeMeasurement m;
    m.roll_deg = rad_to_deg(euler.roll);
    m.pitch_deg = rad_to_deg(euler.pitch);
    for (int a = 0; a < 3; ++a) m.rate_dps[a] = rates[a];
    m.throttle = throttle;
    ControlFlags flags;
    flags.allow_integration = throttle >= iterm_throttle_;
    flags.mixer_saturated = mixer_saturated_;
    const TorqueCommand torque = controller_.update(target, m, flags);
    const MixerResult mix = mixer_.mix({throttle, torque.roll, torque.pitch, torque.yaw});
    motors = mix.motors;
    saturated = mix.saturated;
    if (motor_test_.running())
      motor_test_.request(0, 0.0f, 0.0f, now_us);  // arming ends a bench test
  } else {
    controller_.reset();  // integrators, filters and braking state start clean on every arm
    if (motor_test_requested_) {
      motor_test_.request(params_.get_int(ParamId::kMotTestMotor),
                          params_.get(ParamId::kMotTestThrottle),
                          params_.get(ParamId::kMotTestTime), now_us);
    }
    motors = motor_test_.outputs(now_us, state_machine_.link_fresh());
  }
  motor_test_requested_ = false;
  if (motor_test_.take_finished() && params_.get_int(ParamId::kMotTestMotor) != 0) {
    params_.set(ParamId::kMotTestMotor, 0.0f);  // done: a later set starts a new spin
  }
  mixer_saturated_ = saturated;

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
  t.estimator_ready = in.estimator_ready;
  t.mixer_saturated = saturated;
  t.attitude = q;
  t.roll_deg = rad_to_deg(euler.roll);
  t.pitch_deg = rad_to_deg(euler.pitch);
  t.yaw_deg = rad_to_deg(euler.yaw);
  for (int a = 0; a < 3; ++a) {
    t.rate_dps[a] = rates[a];
    t.axes[a] = controller_.terms(a);
  }
  t.accel_m_s2 = imu.accel_m_s2;
  t.target = target;
  t.throttle = throttle;
  t.motors = motors;
  t.loop = loop_stats_.timing();
  t.hover_throttle = state_machine_.hover_throttle_estimate();
  t.command_sequence = command.sequence;
  t.imu_errors = imu_errors_;
  t.param_version = params_.version();
  return motors;
}

}  // namespace swiftlet
