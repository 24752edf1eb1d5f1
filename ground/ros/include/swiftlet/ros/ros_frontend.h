// RosFrontend: the ground hub's ROS 1 front-end (docs/ros.md). Topics and services under one
// namespace (default /swiftlet), standard message types only, on Debian's roscpp:
//
//   published  imu/data                  sensor_msgs/Imu         every telemetry snapshot (50 Hz)
//              attitude/setpoint         geometry_msgs/Vector3Stamped
//              battery                   sensor_msgs/BatteryState
//              diagnostics               diagnostic_msgs/DiagnosticArray   1 Hz
//              /tf  world -> base_link   (rotation; height when the drone knows it)
//              camera/image/compressed   sensor_msgs/CompressedImage (jpeg), each shown frame
//              camera/image_raw          sensor_msgs/Image (rgb8), decoded only when subscribed
//              camera/camera_info        sensor_msgs/CameraInfo, with each frame
//              status                    std_msgs/String, the drone's status texts
//              param/value               diagnostic_msgs/DiagnosticStatus, every parameter value
//   subscribed joy                       sensor_msgs/Joy: the pilot input (joy_input.h's map)
//              param/get                 std_msgs/String: a name
//              param/set                 diagnostic_msgs/KeyValue: name, value
//   services   arm, disarm, kill         std_srvs/Trigger: answered with the drone's outcome
//              param/list                std_srvs/Trigger: the values follow on param/value
//
// It is one pilot source of the hub (SourceKind::kRos): the hub's rules decide whether its Joy
// input flies. This half is the hub's (C++20); RosNode (ros_node.h, C++17) is roscpp's. roscpp
// calls back on spinner threads; every call into the hub is posted to the hub's event loop,
// and the services wait for the answer there.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <boost/asio/io_context.hpp>

#include "swiftlet/ground/hub.h"
#include "swiftlet/ros/ros_node.h"

namespace swiftlet::ros_frontend {

using RosSettings = ros_node::NodeSettings;

struct RosStats {
  std::uint64_t imu_published = 0, images_published = 0, raw_published = 0;
  std::uint64_t joy_accepted = 0, joy_refused = 0, joy_not_pilot = 0;
  std::uint64_t capture_to_publish_p50_us = 0, capture_to_publish_p99_us = 0;
};

class RosFrontend final : public ground::HubListener {
 public:
  // Connects to the master named by ROS_MASTER_URI; throws std::runtime_error when none answers
  // within settings.master_timeout_s. Call on the hub's thread (or before its loop runs).
  RosFrontend(ground::Hub& hub, boost::asio::io_context& io, RosSettings settings);
  ~RosFrontend();
  RosFrontend(const RosFrontend&) = delete;
  RosFrontend& operator=(const RosFrontend&) = delete;

  void on_telemetry(const ground::ReceivedTelemetry& r) override;
  void on_status_text(const link::StatusTextMessage& m) override;
  void on_param_value(const link::ParamValueMessage& v) override;
  void on_frame(const std::shared_ptr<const ground::MjpegFrame>& frame) override;
  bool wants_frames() const override;

  RosStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swiftlet::ros_frontend
