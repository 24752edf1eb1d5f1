#include "swiftlet/flight/flight_state.h"

namespace swiftlet {

namespace {
// Learning the hover throttle: PT1 time constant and the flying time before it is trusted.
constexpr float kHoverLearnTau = 2.0f;    // s
constexpr float kHoverTrustAfter = 2.0f;  // s
constexpr float kHoverMin = 0.15f;        // clamp of the learnt value (stick units)
constexpr float kHoverMax = 0.85f;
constexpr float kMaxTickGap = 0.1f;  // s; a longer gap is treated as 0.1 s

float clamp01(float v, float lo, float hi) { return v < lo ? lo : (v > hi ? hi : v); }
}  // namespace

const char* to_string(FlightState s) {
  switch (s) {
    case FlightState::kDisarmed:
      return "DISARMED";
    case FlightState::kArmed:
      return "ARMED";
    case FlightState::kFailsafe:
      return "FAILSAFE";
  }
  return "?";
}

const char* to_string(ArmRefusal r) {
  switch (r) {
    case ArmRefusal::kNone:
      return "none";
    case ArmRefusal::kNoLink:
      return "no command link";
    case ArmRefusal::kArmNotReleased:
      return "release arm first";
    case ArmRefusal::kThrottleNotLow:
      return "throttle not low";
    case ArmRefusal::kImuUnhealthy:
      return "IMU unhealthy";
    case ArmRefusal::kEstimatorNotReady:
      return "attitude estimate not ready";
    case ArmRefusal::kTiltTooHigh:
      return "tilted too far";
    case ArmRefusal::kLoopRateLow:
      return "control loop below rate";
  }
  return "?";
}

const char* to_string(FailsafePhase p) {
  switch (p) {
    case FailsafePhase::kNone:
      return "none";
    case FailsafePhase::kHold:
      return "hold";
    case FailsafePhase::kDescend:
      return "descend";
  }
  return "?";
}

const char* to_string(DisarmReason r) {
  switch (r) {
    case DisarmReason::kNone:
      return "none";
    case DisarmReason::kCommand:
      return "command";
    case DisarmReason::kKill:
      return "kill";
    case DisarmReason::kLanded:
      return "landed";
    case DisarmReason::kFailsafeTimeout:
      return "failsafe timeout";
  }
  return "?";
}

void FlightStateMachine::configure(const FlightStateSettings& s) {
  s_ = s;
  land_.configure(s.land);
}

float FlightStateMachine::hover_throttle_estimate() const {
  const float h = hover_learn_s_ >= kHoverTrustAfter ? hover_learnt_ : s_.hover_throttle;
  return clamp01(h, kHoverMin, kHoverMax);
}

ArmRefusal FlightStateMachine::check_arming(const FlightStateInputs& in) const {
  if (!link_fresh_) return ArmRefusal::kNoLink;
  if (in.command.throttle > s_.arm_max_throttle) return ArmRefusal::kThrottleNotLow;
  if (!in.imu_healthy) return ArmRefusal::kImuUnhealthy;
  if (!in.estimator_ready) return ArmRefusal::kEstimatorNotReady;
  if (!(in.tilt_deg < s_.arm_max_tilt_deg)) return ArmRefusal::kTiltTooHigh;
  if (!in.loop_rate_ok) return ArmRefusal::kLoopRateLow;
  if (arm_must_release_ && in.command.arm) return ArmRefusal::kArmNotReleased;
  return ArmRefusal::kNone;
}

void FlightStateMachine::disarm(DisarmReason reason) {
  state_ = FlightState::kDisarmed;
  phase_ = FailsafePhase::kNone;
  last_disarm_ = reason;
  arm_must_release_ = true;
}

void FlightStateMachine::learn_hover_throttle(float throttle, float dt_s) {
  // Only while clearly flying (well above the arming throttle).
  if (throttle <= 2.0f * s_.arm_max_throttle + 0.05f) return;
  if (hover_learn_s_ == 0.0f) hover_learnt_ = throttle;
  hover_learnt_ += (throttle - hover_learnt_) * (dt_s * (1.0f / kHoverLearnTau));  // dt << tau
  hover_learn_s_ += dt_s;
}

void FlightStateMachine::update(const FlightStateInputs& in) {
  float dt_s = 0.0f;
  if (last_update_us_ != 0 && in.now_us > last_update_us_) {
    dt_s = static_cast<float>(in.now_us - last_update_us_) * 1.0e-6f;
    if (dt_s > kMaxTickGap) dt_s = kMaxTickGap;
  }
  last_update_us_ = in.now_us;

  const PilotCommand& cmd = in.command;
  const std::uint64_t timeout_us = static_cast<std::uint64_t>(s_.command_timeout_s * 1.0e6f);
  link_fresh_ = cmd.received_us != 0 &&
                (cmd.received_us >= in.now_us || in.now_us - cmd.received_us <= timeout_us);

  if (cmd.kill) {  // even from a stale command: a kill is never ignored
    if (state_ != FlightState::kDisarmed) disarm(DisarmReason::kKill);
    arm_must_release_ = true;
    refusal_ = check_arming(in);
    return;
  }

  switch (state_) {
    case FlightState::kDisarmed: {
      if (link_fresh_ && !cmd.arm) arm_must_release_ = false;
      refusal_ = check_arming(in);
      if (link_fresh_ && cmd.arm && !arm_must_release_) {
        if (refusal_ == ArmRefusal::kNone) {
          state_ = FlightState::kArmed;
          last_disarm_ = DisarmReason::kNone;
          ++arm_count_;
        } else {
          arm_must_release_ = true;  // a refused attempt never turns into a later arm by itself
        }
      }
      break;
    }
    case FlightState::kArmed: {
      refusal_ = ArmRefusal::kNone;
      if (!link_fresh_) {
        state_ = FlightState::kFailsafe;
        phase_ = FailsafePhase::kHold;
        failsafe_start_us_ = in.now_us;
        failsafe_throttle_ = hover_throttle_estimate();
        fresh_link_s_ = 0.0f;
        land_.reset();
        ++failsafe_count_;
      } else if (!cmd.arm) {
        disarm(DisarmReason::kCommand);
      } else {
        learn_hover_throttle(cmd.throttle, dt_s);
      }
      break;
    }
    case FlightState::kFailsafe: {
      if (link_fresh_ && !cmd.arm) {
        disarm(DisarmReason::kCommand);
        break;
      }
      const float elapsed_s = static_cast<float>(in.now_us - failsafe_start_us_) * 1.0e-6f;
      run_failsafe(in, elapsed_s, dt_s);
      break;
    }
  }
}

void FlightStateMachine::run_failsafe(const FlightStateInputs& in, float elapsed_s, float dt_s) {
  if (phase_ == FailsafePhase::kHold) {
    fresh_link_s_ = (link_fresh_ && in.command.arm) ? fresh_link_s_ + dt_s : 0.0f;
    if (s_.recovery_time_s > 0.0f && fresh_link_s_ >= s_.recovery_time_s) {
      state_ = FlightState::kArmed;
      phase_ = FailsafePhase::kNone;
      return;
    }
    if (elapsed_s >= s_.hold_time_s) phase_ = FailsafePhase::kDescend;
  }
  if (phase_ == FailsafePhase::kDescend) {
    failsafe_throttle_ -= s_.descent_rate * dt_s;
    if (failsafe_throttle_ < s_.min_throttle) failsafe_throttle_ = s_.min_throttle;
    if (land_.update(failsafe_throttle_, hover_throttle_estimate(), in.accel_g, in.gyro_dps,
                     dt_s)) {
      disarm(DisarmReason::kLanded);
      return;
    }
  }
  if (elapsed_s >= s_.max_time_s) disarm(DisarmReason::kFailsafeTimeout);
}

}  // namespace swiftlet
