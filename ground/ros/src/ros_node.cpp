#include "swiftlet/ros/ros_node.h"

#include <chrono>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <diagnostic_msgs/KeyValue.h>
#include <ros/ros.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Joy.h>
#include <std_msgs/String.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_broadcaster.h>

#include "swiftlet/ros/ros_conversions.h"

namespace swiftlet::ros_node {

struct RosNode::Impl {
  NodeSettings s;
  Handlers h;
  std::unique_ptr<ros::NodeHandle> nh;
  ros::Publisher imu, setpoint, battery, diagnostics, compressed, raw, info, frame_status, status,
      param_value;
  ros::Subscriber joy, param_get, param_set;
  ros::ServiceServer arm, disarm, kill, param_list;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf;
  std::unique_ptr<ros::AsyncSpinner> spinner;

  static ros::Time stamp(double age_s) {
    const ros::Time now = ros::Time::now();
    return age_s > 0.0 && age_s < now.toSec() ? now - ros::Duration(age_s) : now;
  }
  static bool answer(const std::function<Outcome()>& f, std_srvs::Trigger::Response& res) {
    const Outcome o = f ? f() : Outcome{false, "not available"};
    res.success = o.ok;
    res.message = o.text;
    return true;
  }
};

RosNode::RosNode(NodeSettings settings, Handlers handlers) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.s = std::move(settings);
  d.h = std::move(handlers);
  static std::once_flag once;
  std::call_once(
      once, [&] { ros::init(ros::M_string{}, d.s.node_name, ros::init_options::NoSigintHandler); });
  const auto until =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(d.s.master_timeout_s);
  while (!ros::master::check()) {
    if (std::chrono::steady_clock::now() > until) {
      const char* uri = std::getenv("ROS_MASTER_URI");
      throw std::runtime_error(std::string("no ROS master at ") +
                               (uri != nullptr ? uri : "ROS_MASTER_URI (unset)") +
                               ": start roscore, or set ROS_MASTER_URI");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  d.nh = std::make_unique<ros::NodeHandle>(d.s.ns);
  ros::NodeHandle& nh = *d.nh;
  d.imu = nh.advertise<sensor_msgs::Imu>("imu/data", 50);
  d.setpoint = nh.advertise<geometry_msgs::Vector3Stamped>("attitude/setpoint", 50);
  d.battery = nh.advertise<sensor_msgs::BatteryState>("battery", 10);
  d.diagnostics = nh.advertise<diagnostic_msgs::DiagnosticArray>("diagnostics", 10);
  d.compressed = nh.advertise<sensor_msgs::CompressedImage>("camera/image/compressed", 5);
  d.raw = nh.advertise<sensor_msgs::Image>("camera/image_raw", 2);
  d.info = nh.advertise<sensor_msgs::CameraInfo>("camera/camera_info", 5);
  d.frame_status = nh.advertise<diagnostic_msgs::DiagnosticStatus>("camera/frame_status", 5);
  d.status = nh.advertise<std_msgs::String>("status", 50);
  d.param_value = nh.advertise<diagnostic_msgs::DiagnosticStatus>("param/value", 200);
  d.tf = std::make_unique<tf2_ros::TransformBroadcaster>();
  d.joy = nh.subscribe<sensor_msgs::Joy>("joy", 10, [&d](const sensor_msgs::Joy::ConstPtr& m) {
    if (d.h.joy) d.h.joy(m->axes, m->buttons);
  });
  d.param_get =
      nh.subscribe<std_msgs::String>("param/get", 50, [&d](const std_msgs::String::ConstPtr& m) {
        if (d.h.get_param) d.h.get_param(m->data);
      });
  d.param_set = nh.subscribe<diagnostic_msgs::KeyValue>(
      "param/set", 50, [&d](const diagnostic_msgs::KeyValue::ConstPtr& m) {
        if (d.h.set_param) d.h.set_param(m->key, m->value);
      });
  using Req = std_srvs::Trigger::Request;
  using Res = std_srvs::Trigger::Response;
  d.arm = nh.advertiseService<Req, Res>(
      "arm", [&d](Req&, Res& res) { return Impl::answer(d.h.arm, res); });
  d.disarm = nh.advertiseService<Req, Res>(
      "disarm", [&d](Req&, Res& res) { return Impl::answer(d.h.disarm, res); });
  d.kill = nh.advertiseService<Req, Res>(
      "kill", [&d](Req&, Res& res) { return Impl::answer(d.h.kill, res); });
  d.param_list = nh.advertiseService<Req, Res>(
      "param/list", [&d](Req&, Res& res) { return Impl::answer(d.h.list_params, res); });
  // Two threads: a service waiting for the hub's answer must not hold up the Joy input.
  d.spinner = std::make_unique<ros::AsyncSpinner>(2);
  d.spinner->start();
}

RosNode::~RosNode() {
  impl_->spinner->stop();
  impl_->nh->shutdown();
}

void RosNode::publish_telemetry(const Snapshot& s, double age_s) {
  Impl& d = *impl_;
  const ros::Time t = Impl::stamp(age_s);
  d.imu.publish(to_imu(s, t, d.s));
  d.setpoint.publish(to_setpoint(s, t, d.s));
  d.battery.publish(to_battery(s, t, d.s));
  d.tf->sendTransform(to_transform(s, t, d.s));
}

void RosNode::publish_diagnostics(const Snapshot& s, const VideoFigures& v, double age_s) {
  impl_->diagnostics.publish(to_diagnostics(s, v, Impl::stamp(age_s)));
}

void RosNode::publish_status(const std::string& text) {
  std_msgs::String m;
  m.data = text;
  impl_->status.publish(m);
}

void RosNode::publish_param(const ParamValue& p) { impl_->param_value.publish(to_param_status(p)); }

void RosNode::publish_frame(const std::vector<std::uint8_t>& jpeg, const FrameInfo& f,
                            double age_s) {
  Impl& d = *impl_;
  const ros::Time t = Impl::stamp(age_s);
  if (d.compressed.getNumSubscribers() > 0) {
    sensor_msgs::CompressedImage m;
    m.header.stamp = t;
    m.header.frame_id = d.s.camera_frame;
    m.format = "jpeg";
    m.data = jpeg;
    d.compressed.publish(m);
  }
  d.info.publish(camera_info(d.s, t));
  if (d.frame_status.getNumSubscribers() > 0) d.frame_status.publish(to_frame_status(f));
}

void RosNode::publish_raw(int width, int height, std::vector<std::uint8_t> rgb, double age_s) {
  sensor_msgs::Image m;
  m.header.stamp = Impl::stamp(age_s);
  m.header.frame_id = impl_->s.camera_frame;
  m.width = static_cast<std::uint32_t>(width);
  m.height = static_cast<std::uint32_t>(height);
  m.encoding = "rgb8";
  m.step = 3 * m.width;
  m.data = std::move(rgb);
  impl_->raw.publish(m);
}

bool RosNode::wants_frames() const {
  return impl_->compressed.getNumSubscribers() + impl_->raw.getNumSubscribers() +
             impl_->info.getNumSubscribers() + impl_->frame_status.getNumSubscribers() >
         0;
}

bool RosNode::wants_raw() const { return impl_->raw.getNumSubscribers() > 0; }

}  // namespace swiftlet::ros_node
