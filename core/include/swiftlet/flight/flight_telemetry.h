// FlightTelemetry: one complete snapshot of the control task, published through a
// TripleBuffer for the comms task to send (the link's telemetry packet packs it).
#pragma once

#include <cstdint>

#include "swiftlet/control/attitude_types.h"
#include "swiftlet/flight/flight_state.h"
#include "swiftlet/hal/motor_outputs.h"
#include "swiftlet/math/quaternion.h"
#include "swiftlet/timing/loop_stats.h"

namespace swiftlet {

struct FlightTelemetry {
  std::uint64_t timestamp_us = 0;
  std::uint32_t tick = 0;
  FlightState state = FlightState::kDisarmed;
  FailsafePhase failsafe_phase = FailsafePhase::kNone;
  ArmRefusal arm_refusal = ArmRefusal::kNoLink;
  DisarmReason last_disarm = DisarmReason::kNone;
  FlightMode mode = FlightMode::kAngle;
  bool link_fresh = false;
  bool imu_healthy = false;
  bool estimator_ready = false;
  bool mixer_saturated = false;
  Quaternion attitude;
  float roll_deg = 0.0f, pitch_deg = 0.0f;  // the angle loop's; heading is in `attitude`
  float rate_dps[3] = {0.0f, 0.0f, 0.0f};
  Vec3 accel_m_s2;        // specific force of this tick's IMU sample, FRD (level at rest: 0, 0, -g)
  AttitudeTarget target;  // what the controller was asked for this tick
  float throttle = 0.0f;  // stick throttle flown (FAILSAFE: its own)
  AxisTerms axes[3];
  MotorOutputs motors;
  LoopTiming loop;
  float hover_throttle = 0.0f;
  std::uint32_t command_sequence = 0;
  std::uint32_t imu_errors = 0;
  std::uint32_t param_version = 0;
};

}  // namespace swiftlet
