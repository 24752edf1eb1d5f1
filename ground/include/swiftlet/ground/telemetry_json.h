// One telemetry snapshot as JSON: `swiftlet link status --json` and the ground station's
// /api/telemetry share it, so the page and the CLI name every field the same way.
#pragma once

#include <nlohmann/json.hpp>

#include "swiftlet/flight/flight_state.h"
#include "swiftlet/ground/axis_term_fields.h"
#include "swiftlet/link/messages.h"
#include "swiftlet/math/angle.h"
#include "swiftlet/math/euler.h"

namespace swiftlet::ground {

// One axis's controller terms, named as axis_term_fields.h says.
inline nlohmann::json axis_terms_to_json(const AxisTerms& a) {
  nlohmann::json j = nlohmann::json::object();
  const auto values = axis_term_values(a);
  for (std::size_t i = 0; i < values.size(); ++i) j[kAxisTermNames[i]] = values[i];
  return j;
}

inline nlohmann::json telemetry_to_json(const link::TelemetryMessage& t) {
  const FlightTelemetry& f = t.flight;
  const EulerZyx e = euler_from_quaternion(f.attitude);
  return {{"state", to_string(f.state)},
          {"arm_refusal", to_string(f.arm_refusal)},
          {"failsafe", to_string(f.failsafe_phase)},
          {"last_disarm", to_string(f.last_disarm)},
          {"link_fresh", f.link_fresh},
          {"mode", f.mode == FlightMode::kAngle ? "angle" : "rate"},
          {"roll_deg", rad_to_deg(e.roll)},
          {"pitch_deg", rad_to_deg(e.pitch)},
          {"yaw_deg", rad_to_deg(e.yaw)},
          {"rate_dps", {f.rate_dps[0], f.rate_dps[1], f.rate_dps[2]}},
          {"accel_m_s2", {f.accel_m_s2.x, f.accel_m_s2.y, f.accel_m_s2.z}},
          {"target_roll", f.target.roll},
          {"target_pitch", f.target.pitch},
          {"target_yaw_rate", f.target.yaw_rate},
          {"throttle", f.throttle},
          {"pid",
           {axis_terms_to_json(f.axes[0]), axis_terms_to_json(f.axes[1]),
            axis_terms_to_json(f.axes[2])}},
          {"hover_throttle", f.hover_throttle},
          {"motors",
           {f.motors.command[0], f.motors.command[1], f.motors.command[2], f.motors.command[3]}},
          {"loop_rate_hz", f.loop.rate_hz},
          {"jitter_p99_us", f.loop.jitter_p99_us},
          {"wake", to_string(f.loop.wake)},
          {"sample_age_p50_us", f.loop.sample_age_known ? nlohmann::json(f.loop.sample_age_p50_us)
                                                        : nlohmann::json(nullptr)},
          {"sample_age_p99_us", f.loop.sample_age_known ? nlohmann::json(f.loop.sample_age_p99_us)
                                                        : nlohmann::json(nullptr)},
          {"battery_v", t.port.battery_v},
          {"battery_cells", t.port.battery_cells},
          {"battery_level", link::battery_grade(t.port)},
          {"height_m", t.has_height() ? nlohmann::json(t.port.height_m) : nlohmann::json(nullptr)},
          {"link_rejected", t.link.rejected},
          {"command_age_ms", t.link.command_age_ms}};
}

}  // namespace swiftlet::ground
