// RosNode: the ROS 1 side of the hub's ROS front-end. It is C++17 and includes none of the
// project's headers: ROS 1's generated messages do not compile as C++20 (they use
// std::allocator<void>::rebind), so everything crosses this boundary as the plain structs
// below, and RosFrontend (ros_frontend.h, C++20) is the hub's side. A ROS 2 node would be
// another file beside this one, with the same structs.
//
// Names under settings.ns (default /swiftlet); docs/ros.md lists every topic and service.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace swiftlet::ros_node {

// One telemetry snapshot, in the drone's own frames (FRD body, NED world) and units.
struct Snapshot {
  double attitude_wxyz[4] = {1, 0, 0, 0};  // body to NED
  double rate_rad_s[3] = {0, 0, 0};        // FRD
  double accel_m_s2[3] = {0, 0, 0};        // specific force, FRD (level at rest: 0, 0, -g)
  double setpoint[3] = {0, 0, 0};  // roll, pitch (rad, or rad/s in rate mode), yaw rate (rad/s)
  bool has_height = false;
  double height_m = 0.0;
  double battery_v = 0.0;
  int battery_cells = 0;               // 0: the drone senses no battery
  std::string battery_level = "none";  // the drone's grading: none, ok, low, critical
  bool imu_healthy = false, failsafe = false, disarmed = true;
  std::string state, failsafe_phase, arm_refusal, last_disarm;
  double loop_rate_hz = 0.0;
  std::uint32_t jitter_p99_us = 0, overruns = 0, imu_errors = 0;
  std::uint32_t drone_received = 0, drone_rejected = 0, ground_received = 0, ground_rejected = 0;
  int command_age_ms = -1;  // -1: no command yet
};

struct VideoFigures {
  bool present = false;
  std::uint32_t shown = 0, concealed = 0, dropped = 0;
  double concealed_percent = 0.0, capture_to_shown_ms = 0.0, sent_fps = 0.0;
};

// What a published frame is: the drone's own JPEG (it arrived whole) or a concealed re-encode.
struct FrameInfo {
  std::uint32_t frame_id = 0;
  bool as_received = false;
  std::uint32_t mcus = 0, mcus_concealed = 0;
};

struct ParamValue {
  std::string name, type, result, unit, description;
  bool ok = true, described = false;  // described: default, min, max, unit, description are set
  double value = 0.0, default_value = 0.0, min = 0.0, max = 0.0;
  int index = 0, count = 0;
};

struct Outcome {
  bool ok = false;
  std::string text;
};

// What the node calls on roscpp's thread. The services may block (the front-end waits up to
// 3 s for the hub's answer); the others return at once.
struct Handlers {
  std::function<void(const std::vector<float>& axes, const std::vector<int>& buttons)> joy;
  std::function<Outcome()> arm, disarm, kill, list_params;
  std::function<void(const std::string& name)> get_param;
  std::function<void(const std::string& name, const std::string& value)> set_param;
};

struct NodeSettings {
  std::string ns = "/swiftlet";
  std::string node_name = "swiftlet_gcs";
  std::string world_frame = "world", base_frame = "base_link", camera_frame = "camera";
  int image_width = 640, image_height = 480;
  double horizontal_fov_rad = 1.2;  // the simulated camera's (sim/camera_scene.h); OV5640 nominal
  double master_timeout_s = 5.0;
};

class RosNode {
 public:
  // Connects to the master named by ROS_MASTER_URI (ros::init once per process) and starts a
  // spinner thread; throws std::runtime_error when no master answers in time.
  RosNode(NodeSettings settings, Handlers handlers);
  ~RosNode();
  RosNode(const RosNode&) = delete;
  RosNode& operator=(const RosNode&) = delete;

  // Stamps: `age_s` seconds before now, on ROS time (the capture or send time, not arrival).
  void publish_telemetry(const Snapshot& s,
                         double age_s);  // imu/data, attitude/setpoint, battery, /tf
  void publish_diagnostics(const Snapshot& s, const VideoFigures& v, double age_s);
  void publish_status(const std::string& text);
  void publish_param(const ParamValue& p);
  // camera/image/compressed, camera/frame_status (what the frame is) and camera_info.
  void publish_frame(const std::vector<std::uint8_t>& jpeg, const FrameInfo& f, double age_s);
  void publish_raw(int width, int height, std::vector<std::uint8_t> rgb, double age_s);
  bool wants_frames() const;  // someone subscribes to the compressed or raw image or camera_info
  bool wants_raw() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swiftlet::ros_node
