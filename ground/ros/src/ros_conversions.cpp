#include "swiftlet/ros/ros_conversions.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace swiftlet::ros_node {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

struct Q {
  double w, x, y, z;
};
Q multiply(const Q& a, const Q& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// Nominal accuracies (docs/ros.md): the estimator's tilt and heading, the gyro and the
// accelerometer as the telemetry carries them; variances on the diagonal.
constexpr double kTiltVar = (3.0 * kDegToRad) * (3.0 * kDegToRad);
constexpr double kHeadingVar = (10.0 * kDegToRad) * (10.0 * kDegToRad);
constexpr double kGyroVar = (0.2 * kDegToRad) * (0.2 * kDegToRad);
constexpr double kAccelVar = 0.05 * 0.05;

diagnostic_msgs::KeyValue kv(const std::string& key, const std::string& value) {
  diagnostic_msgs::KeyValue k;
  k.key = key;
  k.value = value;
  return k;
}
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
// A parameter's value: the shortest text that reads back as the same float ("0.003").
std::string param_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<float>(v));
  return std::string(buf, r.ptr);
}

}  // namespace

geometry_msgs::Quaternion to_enu_flu(const double ned_frd_wxyz[4]) {
  const double* q = ned_frd_wxyz;
  // ENU <- NED: (n, e, d) -> (e, n, -d), a half turn about (1, 1, 0)/sqrt(2);
  // FRD <- FLU: a half turn about x.
  const double s = std::sqrt(0.5);
  const Q enu_ned{0.0, s, s, 0.0}, frd_flu{0.0, 1.0, 0.0, 0.0};
  const Q r = multiply(multiply(enu_ned, {q[0], q[1], q[2], q[3]}), frd_flu);
  const double sign = r.w < 0.0 ? -1.0 : 1.0;  // w >= 0: one of the two equal quaternions
  geometry_msgs::Quaternion out;
  out.w = sign * r.w;
  out.x = sign * r.x;
  out.y = sign * r.y;
  out.z = sign * r.z;
  return out;
}

sensor_msgs::Imu to_imu(const Snapshot& s, const ros::Time& stamp, const NodeSettings& n) {
  sensor_msgs::Imu m;
  m.header.stamp = stamp;
  m.header.frame_id = n.base_frame;
  m.orientation = to_enu_flu(s.attitude_wxyz);
  m.orientation_covariance = {kTiltVar, 0, 0, 0, kTiltVar, 0, 0, 0, kHeadingVar};
  // FRD -> FLU: y and z change sign.
  m.angular_velocity.x = s.rate_rad_s[0];
  m.angular_velocity.y = -s.rate_rad_s[1];
  m.angular_velocity.z = -s.rate_rad_s[2];
  m.angular_velocity_covariance = {kGyroVar, 0, 0, 0, kGyroVar, 0, 0, 0, kGyroVar};
  m.linear_acceleration.x = s.accel_m_s2[0];
  m.linear_acceleration.y = -s.accel_m_s2[1];
  m.linear_acceleration.z = -s.accel_m_s2[2];  // level at rest: +g, as REP 145 has it
  m.linear_acceleration_covariance = {kAccelVar, 0, 0, 0, kAccelVar, 0, 0, 0, kAccelVar};
  return m;
}

geometry_msgs::TransformStamped to_transform(const Snapshot& s, const ros::Time& stamp,
                                             const NodeSettings& n) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = stamp;
  m.header.frame_id = n.world_frame;
  m.child_frame_id = n.base_frame;
  m.transform.rotation = to_enu_flu(s.attitude_wxyz);
  m.transform.translation.z = s.has_height ? s.height_m : 0.0;  // no position: 0 in x and y
  return m;
}

sensor_msgs::BatteryState to_battery(const Snapshot& s, const ros::Time& stamp,
                                     const NodeSettings& n) {
  sensor_msgs::BatteryState m;
  m.header.stamp = stamp;
  m.header.frame_id = n.base_frame;
  m.voltage = static_cast<float>(s.battery_v);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  m.current = m.charge = m.capacity = m.design_capacity = m.percentage = nan;  // not measured
  m.power_supply_status = sensor_msgs::BatteryState::POWER_SUPPLY_STATUS_DISCHARGING;
  m.power_supply_health = sensor_msgs::BatteryState::POWER_SUPPLY_HEALTH_UNKNOWN;
  m.power_supply_technology = sensor_msgs::BatteryState::POWER_SUPPLY_TECHNOLOGY_LIPO;
  m.present = s.battery_cells > 0;
  // The drone measures the pack, not each cell: one NaN per cell, as BatteryState asks.
  m.cell_voltage.assign(static_cast<std::size_t>(std::max(0, s.battery_cells)), nan);
  return m;
}

geometry_msgs::Vector3Stamped to_setpoint(const Snapshot& s, const ros::Time& stamp,
                                          const NodeSettings& n) {
  geometry_msgs::Vector3Stamped m;
  m.header.stamp = stamp;
  m.header.frame_id = n.base_frame + "_frd";
  m.vector.x = s.setpoint[0];
  m.vector.y = s.setpoint[1];
  m.vector.z = s.setpoint[2];
  return m;
}

diagnostic_msgs::DiagnosticArray to_diagnostics(const Snapshot& s, const VideoFigures& v,
                                                const ros::Time& stamp) {
  diagnostic_msgs::DiagnosticArray a;
  a.header.stamp = stamp;
  diagnostic_msgs::DiagnosticStatus flight;
  flight.name = "swiftlet: flight";
  flight.hardware_id = "swiftlet";
  const bool battery_critical = s.battery_level == "critical";
  flight.level = !s.imu_healthy || battery_critical       ? diagnostic_msgs::DiagnosticStatus::ERROR
                 : s.failsafe || s.battery_level == "low" ? diagnostic_msgs::DiagnosticStatus::WARN
                                                          : diagnostic_msgs::DiagnosticStatus::OK;
  flight.message = s.state + (s.disarmed ? ", arming: " + s.arm_refusal : std::string());
  if (s.battery_level == "low") flight.message += ", battery low: land soon";
  if (battery_critical) flight.message += ", battery critical: land now";
  flight.values = {kv("state", s.state),
                   kv("failsafe", s.failsafe_phase),
                   kv("arm_refusal", s.arm_refusal),
                   kv("last_disarm", s.last_disarm),
                   kv("loop_rate_hz", number(s.loop_rate_hz)),
                   kv("jitter_p99_us", number(s.jitter_p99_us)),
                   kv("overruns", number(s.overruns)),
                   kv("imu_errors", number(s.imu_errors)),
                   kv("battery_v", number(s.battery_v)),
                   kv("battery_cells", number(s.battery_cells)),
                   kv("battery_level", s.battery_level),
                   kv("drone_received", number(s.drone_received)),
                   kv("drone_rejected", number(s.drone_rejected)),
                   kv("command_age_ms", s.command_age_ms < 0 ? "none" : number(s.command_age_ms)),
                   kv("ground_received", number(s.ground_received)),
                   kv("ground_rejected", number(s.ground_rejected))};
  a.status.push_back(flight);
  if (v.present) {
    diagnostic_msgs::DiagnosticStatus d;
    d.name = "swiftlet: video";
    d.hardware_id = "swiftlet";
    d.level = diagnostic_msgs::DiagnosticStatus::OK;
    d.message = number(v.sent_fps) + " FPS sent";
    d.values = {kv("frames_shown", number(v.shown)),
                kv("frames_concealed", number(v.concealed)),
                kv("frames_dropped", number(v.dropped)),
                kv("concealed_percent", number(v.concealed_percent)),
                kv("capture_to_shown_p50_ms", number(v.capture_to_shown_ms)),
                kv("sent_fps", number(v.sent_fps))};
    a.status.push_back(d);
  }
  return a;
}

sensor_msgs::CameraInfo camera_info(const NodeSettings& n, const ros::Time& stamp) {
  sensor_msgs::CameraInfo c;
  c.header.stamp = stamp;
  c.header.frame_id = n.camera_frame;
  c.width = static_cast<std::uint32_t>(n.image_width);
  c.height = static_cast<std::uint32_t>(n.image_height);
  c.distortion_model = "plumb_bob";
  c.D = {0.0, 0.0, 0.0, 0.0, 0.0};
  const double focal = 0.5 * n.image_width / std::tan(0.5 * n.horizontal_fov_rad);  // square pixels
  const double cx = 0.5 * n.image_width, cy = 0.5 * n.image_height;
  c.K = {focal, 0.0, cx, 0.0, focal, cy, 0.0, 0.0, 1.0};
  c.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  c.P = {focal, 0.0, cx, 0.0, 0.0, focal, cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  return c;
}

diagnostic_msgs::DiagnosticStatus to_param_status(const ParamValue& p) {
  diagnostic_msgs::DiagnosticStatus s;
  s.name = p.name;
  s.hardware_id = "swiftlet";
  s.level = p.ok ? diagnostic_msgs::DiagnosticStatus::OK : diagnostic_msgs::DiagnosticStatus::ERROR;
  s.message = p.result;
  s.values = {kv("value", param_number(p.value)), kv("type", p.type),
              kv("index", std::to_string(p.index)), kv("count", std::to_string(p.count))};
  if (p.described) {
    s.values.push_back(kv("default", param_number(p.default_value)));
    s.values.push_back(kv("min", param_number(p.min)));
    s.values.push_back(kv("max", param_number(p.max)));
    s.values.push_back(kv("unit", p.unit));
    s.values.push_back(kv("description", p.description));
  }
  return s;
}

diagnostic_msgs::DiagnosticStatus to_frame_status(const FrameInfo& f) {
  diagnostic_msgs::DiagnosticStatus s;
  s.name = "frame " + std::to_string(f.frame_id);
  s.hardware_id = "swiftlet";
  s.level = f.as_received ? diagnostic_msgs::DiagnosticStatus::OK
                          : diagnostic_msgs::DiagnosticStatus::WARN;
  s.message = f.as_received ? "as received"
                            : "concealed " + std::to_string(f.mcus_concealed) + " of " +
                                  std::to_string(f.mcus) + " MCUs, re-encoded";
  s.values = {kv("frame_id", std::to_string(f.frame_id)), kv("mcus", std::to_string(f.mcus)),
              kv("mcus_concealed", std::to_string(f.mcus_concealed))};
  return s;
}

}  // namespace swiftlet::ros_node
