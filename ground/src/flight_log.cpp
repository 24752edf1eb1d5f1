#include "swiftlet/ground/flight_log.h"

#include <cmath>
#include <cstdio>

#include "swiftlet/flight/flight_state.h"
#include "swiftlet/ground/axis_term_fields.h"
#include "swiftlet/math/angle.h"
#include "swiftlet/math/euler.h"

namespace swiftlet::ground {

namespace {

// Shortest text that reads back as the same float (%.6g): no "0.30000001" noise in the file.
void put(std::string& out, double v) {
  out += ',';
  if (!std::isfinite(v)) return;  // empty cell
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  out += buf;
}
void put(std::string& out, const char* text) {
  out += ',';
  out += text;
}

}  // namespace

const std::string& flight_log_header() {
  static const std::string header = [] {
    std::string h =
        "time_s,tick,state,failsafe,arm_refusal,mode,roll_deg,pitch_deg,yaw_deg,p_dps,q_dps,"
        "r_dps,target_roll,target_pitch,target_yaw_rate,throttle,m1,m2,m3,m4,height_m,battery_v,"
        "loop_rate_hz,jitter_p99_us,overruns,rejected,command_age_ms";
    for (const char* axis : kAxisNames)
      for (const char* term : kAxisTermNames) h += std::string(",") + axis + "_" + term;
    return h;
  }();
  return header;
}

std::string flight_log_fields(const link::TelemetryMessage& t) {
  const FlightTelemetry& f = t.flight;
  const EulerZyx e = euler_from_quaternion(f.attitude);
  std::string out = std::to_string(f.tick);
  put(out, to_string(f.state));
  put(out, to_string(f.failsafe_phase));
  put(out, to_string(f.arm_refusal));
  put(out, f.mode == FlightMode::kAngle ? "angle" : "rate");
  for (float v :
       {rad_to_deg(e.roll), rad_to_deg(e.pitch), rad_to_deg(e.yaw), f.rate_dps[0], f.rate_dps[1],
        f.rate_dps[2], f.target.roll, f.target.pitch, f.target.yaw_rate, f.throttle,
        f.motors.command[0], f.motors.command[1], f.motors.command[2], f.motors.command[3]}) {
    put(out, static_cast<double>(v));
  }
  put(out, t.has_height() ? static_cast<double>(t.port.height_m) : NAN);
  put(out, static_cast<double>(t.port.battery_v));
  put(out, static_cast<double>(f.loop.rate_hz));
  put(out, static_cast<double>(f.loop.jitter_p99_us));
  put(out, static_cast<double>(f.loop.overruns));
  put(out, static_cast<double>(t.link.rejected));
  put(out, t.link.command_age_ms == 0xFFFF ? NAN : static_cast<double>(t.link.command_age_ms));
  for (const AxisTerms& a : f.axes) {
    for (float v : axis_term_values(a)) put(out, static_cast<double>(v));
  }
  return out;
}

std::string flight_log_row(double time_s, const link::TelemetryMessage& t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f,", time_s);
  return buf + flight_log_fields(t);
}

}  // namespace swiftlet::ground
