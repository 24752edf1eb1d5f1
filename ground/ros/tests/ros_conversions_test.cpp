// The drone's FRD/NED telemetry as ROS's FLU/ENU messages (REP 103): level and north is a
// quarter turn about z in ENU; a nose-up pitch stays a nose-up pitch; rates and specific force
// change sign in y and z; the camera matrix of the simulated camera.
#include "swiftlet/ros/ros_conversions.h"

#include <array>
#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

namespace swiftlet::ros_node {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::array<double, 4> from_euler_zyx(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2), cp = std::cos(pitch / 2),
               sp = std::sin(pitch / 2), cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
          cr * cp * sy - sr * sp * cy};
}

// Rotates v by q (Hamilton, body to world).
std::array<double, 3> rotate(const geometry_msgs::Quaternion& q, std::array<double, 3> v) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  return {r[0][0] * v[0] + r[0][1] * v[1] + r[0][2] * v[2],
          r[1][0] * v[0] + r[1][1] * v[1] + r[1][2] * v[2],
          r[2][0] * v[0] + r[2][1] * v[1] + r[2][2] * v[2]};
}

TEST(RosConversions, LevelFacingNorthIsAQuarterTurnInEnu) {
  const double level[4] = {1, 0, 0, 0};
  const geometry_msgs::Quaternion q = to_enu_flu(level);
  // The body's forward axis (FLU x) points north: ENU (0, 1, 0); up stays up.
  const auto forward = rotate(q, {1, 0, 0});
  EXPECT_NEAR(forward[0], 0.0, 1e-6);
  EXPECT_NEAR(forward[1], 1.0, 1e-6);
  const auto up = rotate(q, {0, 0, 1});
  EXPECT_NEAR(up[2], 1.0, 1e-6);
  EXPECT_NEAR(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z, 1.0, 1e-6);
}

TEST(RosConversions, AttitudeAxesMapFromFrdNedToFluEnu) {
  // Yaw 90° (east), pitch 20° nose up, roll 10° right wing down.
  const double roll = 10 * kPi / 180, pitch = 20 * kPi / 180, yaw = 90 * kPi / 180;
  const geometry_msgs::Quaternion q = to_enu_flu(from_euler_zyx(roll, pitch, yaw).data());
  const auto forward = rotate(q, {1, 0, 0});  // east and up by the pitch
  EXPECT_NEAR(forward[0], std::cos(pitch), 1e-5);
  EXPECT_NEAR(forward[2], std::sin(pitch), 1e-5);
  const auto left = rotate(q, {0, 1, 0});  // right wing down: the left wing rises
  EXPECT_NEAR(left[2], std::sin(roll) * std::cos(pitch), 1e-5);
}

TEST(RosConversions, ImuRatesAndSpecificForceAreFlu) {
  Snapshot t;
  t.rate_rad_s[0] = 10 * kPi / 180;
  t.rate_rad_s[1] = 20 * kPi / 180;
  t.rate_rad_s[2] = -30 * kPi / 180;
  t.accel_m_s2[0] = 0.5;
  t.accel_m_s2[1] = 0.25;
  t.accel_m_s2[2] = -9.81;  // level at rest in FRD: -g on z
  const sensor_msgs::Imu m = to_imu(t, ros::Time(12, 5), NodeSettings{});
  EXPECT_EQ(m.header.frame_id, "base_link");
  EXPECT_EQ(m.header.stamp, ros::Time(12, 5));
  EXPECT_NEAR(m.angular_velocity.x, 10 * kPi / 180, 1e-6);
  EXPECT_NEAR(m.angular_velocity.y, -20 * kPi / 180, 1e-6);
  EXPECT_NEAR(m.angular_velocity.z, 30 * kPi / 180, 1e-6);
  EXPECT_NEAR(m.linear_acceleration.x, 0.5, 1e-6);
  EXPECT_NEAR(m.linear_acceleration.y, -0.25, 1e-6);
  EXPECT_NEAR(m.linear_acceleration.z, 9.81, 1e-5);  // +g up, as REP 145 has it
  EXPECT_GT(m.orientation_covariance[0], 0.0);
}

TEST(RosConversions, HeightGoesIntoTheTransformOnlyWhenKnown) {
  Snapshot t;
  t.has_height = true;
  t.height_m = 1.25;
  EXPECT_NEAR(to_transform(t, ros::Time(1, 0), NodeSettings{}).transform.translation.z, 1.25, 1e-6);
  t.has_height = false;
  EXPECT_EQ(to_transform(t, ros::Time(1, 0), NodeSettings{}).transform.translation.z, 0.0);
  EXPECT_EQ(to_transform(t, ros::Time(1, 0), NodeSettings{}).child_frame_id, "base_link");
}

TEST(RosConversions, CameraInfoOfTheSimulatedCamera) {
  const sensor_msgs::CameraInfo c = camera_info(NodeSettings{}, ros::Time(1, 0));
  EXPECT_EQ(c.width, 640u);
  EXPECT_NEAR(c.K[0], 320.0 / std::tan(0.6), 1e-9);  // f = (W/2) / tan(HFOV/2)
  EXPECT_EQ(c.K[0], c.K[4]);
  EXPECT_EQ(c.K[2], 320.0);
  EXPECT_EQ(c.K[5], 240.0);
  EXPECT_EQ(c.distortion_model, "plumb_bob");
}

std::string value_of(const diagnostic_msgs::DiagnosticStatus& s, const std::string& key) {
  for (const auto& kv : s.values)
    if (kv.key == key) return kv.value;
  return "(missing)";
}

TEST(RosConversions, DiagnosticsSayTheStateAndTheRefusal) {
  Snapshot t;
  t.imu_healthy = true;
  t.state = "DISARMED";
  t.arm_refusal = "throttle not low";
  const auto a = to_diagnostics(t, VideoFigures{}, ros::Time(1, 0));
  ASSERT_EQ(a.status.size(), 1u);
  EXPECT_EQ(a.status[0].level, diagnostic_msgs::DiagnosticStatus::OK);
  EXPECT_NE(a.status[0].message.find("throttle not low"), std::string::npos) << a.status[0].message;
  t.imu_healthy = false;
  EXPECT_EQ(to_diagnostics(t, VideoFigures{}, ros::Time(1, 0)).status[0].level,
            diagnostic_msgs::DiagnosticStatus::ERROR);
  t.imu_healthy = true;
  t.failsafe = true;
  EXPECT_EQ(to_diagnostics(t, VideoFigures{}, ros::Time(1, 0)).status[0].level,
            diagnostic_msgs::DiagnosticStatus::WARN);
}

// The drone's battery grading: a warning when low, an error when critical, and the pack's cells.
TEST(RosConversions, TheBatteryLevelIsADiagnosticAndTheCellsAreInBatteryState) {
  Snapshot t;
  t.imu_healthy = true;
  t.state = "ARMED";
  t.battery_v = 7.0;
  t.battery_cells = 2;
  t.battery_level = "ok";
  EXPECT_EQ(to_diagnostics(t, VideoFigures{}, ros::Time(1, 0)).status[0].level,
            diagnostic_msgs::DiagnosticStatus::OK);
  t.battery_level = "low";
  auto d = to_diagnostics(t, VideoFigures{}, ros::Time(1, 0)).status[0];
  EXPECT_EQ(d.level, diagnostic_msgs::DiagnosticStatus::WARN);
  EXPECT_NE(d.message.find("battery low: land soon"), std::string::npos) << d.message;
  EXPECT_EQ(value_of(d, "battery_level"), "low");
  t.battery_level = "critical";
  d = to_diagnostics(t, VideoFigures{}, ros::Time(1, 0)).status[0];
  EXPECT_EQ(d.level, diagnostic_msgs::DiagnosticStatus::ERROR);
  EXPECT_NE(d.message.find("land now"), std::string::npos) << d.message;
  const auto b = to_battery(t, ros::Time(1, 0), NodeSettings{});
  EXPECT_TRUE(b.present);
  ASSERT_EQ(b.cell_voltage.size(), 2u);
  EXPECT_TRUE(std::isnan(b.cell_voltage[0]));
  t.battery_cells = 0;
  t.battery_level = "none";
  EXPECT_FALSE(to_battery(t, ros::Time(1, 0), NodeSettings{}).present);
}

TEST(RosConversions, ParamValueReadsBackAsTheSameFloat) {
  ParamValue p;
  p.name = "pid.roll.kp";
  p.type = "float";
  p.value = static_cast<double>(0.123456789f);
  p.index = 3;
  p.count = 40;
  auto s = to_param_status(p);
  EXPECT_EQ(s.level, diagnostic_msgs::DiagnosticStatus::OK);
  EXPECT_EQ(std::strtof(value_of(s, "value").c_str(), nullptr), 0.123456789f)
      << value_of(s, "value");
  EXPECT_EQ(value_of(s, "index"), "3");
  p.value = static_cast<double>(0.003f);
  EXPECT_EQ(value_of(to_param_status(p), "value"), "0.003")
      << "the shortest text, as a user typed it";
  EXPECT_EQ(value_of(s, "unit"), "(missing)");  // not described: no metadata
  p.described = true;
  p.unit = "1/s";
  p.ok = false;
  s = to_param_status(p);
  EXPECT_EQ(s.level, diagnostic_msgs::DiagnosticStatus::ERROR);
  EXPECT_EQ(value_of(s, "unit"), "1/s");
}

TEST(RosConversions, FrameStatusWarnsOfAConcealedFrame) {
  FrameInfo f;
  f.frame_id = 7;
  f.as_received = true;
  f.mcus = 1200;
  EXPECT_EQ(to_frame_status(f).level, diagnostic_msgs::DiagnosticStatus::OK);
  f.as_received = false;
  f.mcus_concealed = 30;
  const auto s = to_frame_status(f);
  EXPECT_EQ(s.level, diagnostic_msgs::DiagnosticStatus::WARN);
  EXPECT_EQ(s.message, "concealed 30 of 1200 MCUs, re-encoded");
  EXPECT_EQ(value_of(s, "frame_id"), "7");
}

}  // namespace
}  // namespace swiftlet::ros_node
