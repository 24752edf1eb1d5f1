// Flight states, arming refusals and failsafe: DISARMED -> ARMED -> FAILSAFE -> DISARMED.
//
//   DISARMED --arm rising edge, all checks pass--> ARMED
//   ARMED    --arm released--> DISARMED            ARMED --command older than fs.timeout-->
//   FAILSAFE FAILSAFE stage 1 (hold): level, hover throttle, fs.hold_time; fresh commands with arm
//   held
//            for fs.recovery_time --> ARMED
//   FAILSAFE stage 2 (descend): level, throttle ramps down at fs.descent_rate to fs.min_throttle
//   FAILSAFE --landed, or fs.max_time elapsed, or arm released on a fresh link--> DISARMED
//   any      --kill--> DISARMED (arming then needs the arm flag released first)
#pragma once

#include <cstdint>

#include "swiftlet/flight/land_detector.h"
#include "swiftlet/flight/pilot_command.h"

namespace swiftlet {

enum class FlightState : std::uint8_t { kDisarmed = 0, kArmed = 1, kFailsafe = 2 };

// Why arming is (or would be) refused; the first failing check in this order.
enum class ArmRefusal : std::uint8_t {
  kNone = 0,
  kNoLink,          // no command newer than fs.timeout
  kArmNotReleased,  // after kill, failsafe or a refused attempt: release arm first
  kThrottleNotLow,
  kImuUnhealthy,
  kEstimatorNotReady,
  kTiltTooHigh,
  kLoopRateLow,
};

enum class FailsafePhase : std::uint8_t { kNone = 0, kHold = 1, kDescend = 2 };

enum class DisarmReason : std::uint8_t {
  kNone = 0,
  kCommand,
  kKill,
  kLanded,
  kFailsafeTimeout,
};

const char* to_string(FlightState s);
const char* to_string(ArmRefusal r);
const char* to_string(FailsafePhase p);
const char* to_string(DisarmReason r);

struct FlightStateSettings {
  float arm_max_throttle = 0.05f;
  float arm_max_tilt_deg = 25.0f;
  float arm_min_loop_ratio = 0.95f;
  float command_timeout_s = 0.5f;
  float hold_time_s = 1.0f;
  float hover_throttle = 0.45f;  // fallback when none was learnt
  float descent_rate = 0.1f;     // throttle per second
  float min_throttle = 0.1f;
  float max_time_s = 20.0f;
  float recovery_time_s = 0.5f;
  LandDetectorSettings land;
};

// What the state machine reads each tick.
struct FlightStateInputs {
  std::uint64_t now_us = 0;
  PilotCommand command;
  float tilt_deg = 0.0f;
  bool imu_healthy = false;
  bool estimator_ready = false;
  bool loop_rate_ok = false;
  float accel_g = 1.0f;   // |specific force| / g
  float gyro_dps = 0.0f;  // |angular rate|
};

class FlightStateMachine {
 public:
  void configure(const FlightStateSettings& s);
  void update(const FlightStateInputs& in);

  FlightState state() const { return state_; }
  FailsafePhase failsafe_phase() const { return phase_; }
  ArmRefusal arm_refusal() const { return refusal_; }  // valid while DISARMED
  DisarmReason last_disarm() const { return last_disarm_; }
  bool link_fresh() const { return link_fresh_; }
  bool armed() const { return state_ != FlightState::kDisarmed; }
  // Throttle FAILSAFE flies (stick units); valid in FAILSAFE.
  float failsafe_throttle() const { return failsafe_throttle_; }
  float hover_throttle_estimate() const;
  std::uint32_t arm_count() const { return arm_count_; }
  std::uint32_t failsafe_count() const { return failsafe_count_; }

 private:
  ArmRefusal check_arming(const FlightStateInputs& in) const;
  void disarm(DisarmReason reason);
  void learn_hover_throttle(float throttle, float dt_s);
  void run_failsafe(const FlightStateInputs& in, float elapsed_s, float dt_s);

  FlightStateSettings s_;
  FlightState state_ = FlightState::kDisarmed;
  FailsafePhase phase_ = FailsafePhase::kNone;
  ArmRefusal refusal_ = ArmRefusal::kNoLink;
  DisarmReason last_disarm_ = DisarmReason::kNone;
  bool link_fresh_ = false;
  bool arm_must_release_ = true;  // power-on with arm already set must not arm
  std::uint64_t last_update_us_ = 0;
  std::uint64_t failsafe_start_us_ = 0;
  float fresh_link_s_ = 0.0f;  // how long commands have been fresh during stage 1
  float failsafe_throttle_ = 0.0f;
  float hover_learnt_ = 0.0f;
  float hover_learn_s_ = 0.0f;  // flying time the hover estimate rests on
  LandDetector land_;
  std::uint32_t arm_count_ = 0;
  std::uint32_t failsafe_count_ = 0;
};

}  // namespace swiftlet
