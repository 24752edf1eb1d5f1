// The drone's snapshot as ROS messages (docs/ros.md has every field). The drone's frames are FRD
// body / NED world; ROS's are FLU body / ENU world (REP 103), so attitude, rates and specific
// force are turned here, in one place. C++17 (ROS 1 messages), tested without a master.
#pragma once

#include <string>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <sensor_msgs/BatteryState.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Imu.h>

#include "swiftlet/ros/ros_node.h"

namespace swiftlet::ros_node {

// Body (FRD) to NED quaternion (w, x, y, z) -> body (FLU) to ENU, as geometry_msgs wants it.
geometry_msgs::Quaternion to_enu_flu(const double ned_frd_wxyz[4]);

sensor_msgs::Imu to_imu(const Snapshot& s, const ros::Time& stamp, const NodeSettings& n);
geometry_msgs::TransformStamped to_transform(const Snapshot& s, const ros::Time& stamp,
                                             const NodeSettings& n);
sensor_msgs::BatteryState to_battery(const Snapshot& s, const ros::Time& stamp,
                                     const NodeSettings& n);
// In the drone's own FRD convention (frame "<base>_frd").
geometry_msgs::Vector3Stamped to_setpoint(const Snapshot& s, const ros::Time& stamp,
                                          const NodeSettings& n);
diagnostic_msgs::DiagnosticArray to_diagnostics(const Snapshot& s, const VideoFigures& v,
                                                const ros::Time& stamp);
// A parameter's value (param/value) and a shown frame's status (camera/frame_status).
diagnostic_msgs::DiagnosticStatus to_param_status(const ParamValue& p);
diagnostic_msgs::DiagnosticStatus to_frame_status(const FrameInfo& f);
// A pinhole camera, no distortion: the simulated camera exactly; the OV5640's lens nominally.
sensor_msgs::CameraInfo camera_info(const NodeSettings& n, const ros::Time& stamp);

}  // namespace swiftlet::ros_node
