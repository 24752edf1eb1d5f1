#include "swiftlet/ros/ros_frontend.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <future>
#include <optional>

#include <boost/asio/post.hpp>

#include "jpeg_codec.h"
#include "monotonic_clock.h"
#include "swiftlet/ground/arm_request.h"
#include "swiftlet/ground/latency_window.h"
#include "swiftlet/params/param_types.h"
#include "swiftlet/ros/joy_input.h"

namespace swiftlet::ros_frontend {

namespace asio = boost::asio;
using ground::ReceivedTelemetry;
using ros_node::Outcome;

namespace {

using Answer = std::shared_ptr<std::promise<Outcome>>;

constexpr auto kServiceWait = std::chrono::seconds(3);  // the hub answers within 1.5 s, or says why
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

double age_s(std::uint64_t steady_us) {
  const std::uint64_t now = ports::monotonic_us();
  return now > steady_us ? static_cast<double>(now - steady_us) * 1e-6 : 0.0;
}

ros_node::Snapshot to_snapshot(const link::TelemetryMessage& t,
                               const ground::GroundLinkStats& link) {
  const FlightTelemetry& f = t.flight;
  ros_node::Snapshot s;
  s.attitude_wxyz[0] = f.attitude.w;
  s.attitude_wxyz[1] = f.attitude.x;
  s.attitude_wxyz[2] = f.attitude.y;
  s.attitude_wxyz[3] = f.attitude.z;
  for (int a = 0; a < 3; ++a) s.rate_rad_s[a] = f.rate_dps[a] * kDegToRad;
  s.accel_m_s2[0] = f.accel_m_s2.x;
  s.accel_m_s2[1] = f.accel_m_s2.y;
  s.accel_m_s2[2] = f.accel_m_s2.z;
  s.setpoint[0] = f.target.roll * kDegToRad;
  s.setpoint[1] = f.target.pitch * kDegToRad;
  s.setpoint[2] = f.target.yaw_rate * kDegToRad;
  s.has_height = t.has_height();
  s.height_m = s.has_height ? t.port.height_m : 0.0;
  s.battery_v = t.port.battery_v;
  s.battery_cells = t.port.battery_cells;
  s.battery_level = link::battery_grade(t.port);
  s.imu_healthy = f.imu_healthy;
  s.failsafe = f.state == FlightState::kFailsafe;
  s.disarmed = f.state == FlightState::kDisarmed;
  s.state = to_string(f.state);
  s.failsafe_phase = to_string(f.failsafe_phase);
  s.arm_refusal = to_string(f.arm_refusal);
  s.last_disarm = to_string(f.last_disarm);
  s.loop_rate_hz = f.loop.rate_hz;
  s.jitter_p99_us = f.loop.jitter_p99_us;
  s.overruns = f.loop.overruns;
  s.imu_errors = f.imu_errors;
  s.drone_received = t.link.received;
  s.drone_rejected = t.link.rejected;
  s.ground_received = link.received;
  s.ground_rejected = link.rejected;
  s.command_age_ms = t.link.command_age_ms == 0xFFFF ? -1 : t.link.command_age_ms;
  return s;
}

ros_node::VideoFigures to_figures(const ground::VideoSummary* v) {
  ros_node::VideoFigures f;
  if (v == nullptr) return f;
  f.present = true;
  f.shown = v->stats.frames_shown;
  f.concealed = v->stats.frames_concealed;
  f.dropped = v->stats.frames_dropped;
  f.concealed_percent = v->stats.concealed_percent();
  f.capture_to_shown_ms = static_cast<double>(v->capture_latency_p50_us) / 1000.0;
  f.sent_fps = v->sent_fps;
  return f;
}

}  // namespace

struct RosFrontend::Impl {
  ground::Hub& hub;
  asio::io_context& io;
  RosSettings s;
  ground::SourceId source = ground::kNoClient;
  std::unique_ptr<ros_node::RosNode> node;

  // The hub thread's.
  ground::ArmRequest arm{"the Joy deadman held"};
  Answer arm_answer;  // the service call waiting for arm's pending request
  std::uint64_t next_diagnostics_us = 0;
  ground::LatencyWindow publish_latency{512};

  mutable std::mutex stats_mutex;
  RosStats stats;

  // image_raw: decoded on a thread of its own, the newest frame wins.
  std::thread raw_thread;
  std::mutex raw_mutex;
  std::condition_variable raw_cv;
  std::shared_ptr<const ground::MjpegFrame> raw_next;
  bool raw_stop = false;

  Impl(ground::Hub& h, asio::io_context& i, RosSettings settings)
      : hub(h), io(i), s(std::move(settings)) {}

  template <typename F>
  void count(F&& f) {
    std::lock_guard lock(stats_mutex);
    f(stats);
  }

  static void answer(Answer& a, bool ok, std::string text) {
    if (a) a->set_value({ok, std::move(text)});
    a.reset();
  }

  // Runs `start` on the hub's thread and waits (on roscpp's) for its answer.
  Outcome serve(std::function<void(Answer)> start) {
    auto a = std::make_shared<std::promise<Outcome>>();
    auto done = a->get_future();
    asio::post(io, [start = std::move(start), a]() mutable { start(a); });
    if (done.wait_for(kServiceWait) != std::future_status::ready)
      return {false, "no answer from the ground station"};
    return done.get();
  }

  // --- called on roscpp's threads --------------------------------------------------------------

  void on_joy(const std::vector<float>& axes, const std::vector<int>& buttons) {
    const JoyReading r = read_joy(axes, buttons, false);
    if (!r.ok()) {
      count([](RosStats& st) { ++st.joy_refused; });
      std::fprintf(stderr, "swiftlet gcs: ROS Joy refused, not flown: %s\n", r.error.c_str());
      return;
    }
    asio::post(io, [this, in = r.input]() mutable {
      in.arm = arm.on();
      const ground::InputResult result = hub.pilot_input(source, in);
      count([&](RosStats& st) {
        if (result == ground::InputResult::kAccepted)
          ++st.joy_accepted;
        else if (result == ground::InputResult::kNotPilot)
          ++st.joy_not_pilot;
        else
          ++st.joy_refused;
      });
    });
  }

  void on_set_param(const std::string& name, const std::string& value) {
    char* end = nullptr;
    const float v = std::strtof(value.c_str(), &end);
    if (value.empty() || end == nullptr || *end != '\0' || !std::isfinite(v)) {
      std::fprintf(stderr, "swiftlet gcs: ROS param/set %s: '%s' is not a number\n", name.c_str(),
                   value.c_str());
      return;
    }
    asio::post(io, [this, name, v] { hub.set_param(name, v); });
  }

  // --- on the hub's thread ---------------------------------------------------------------------

  std::string not_flying_reason() const {
    const ground::SourceId pilot = hub.pilot();
    if (pilot != ground::kNoClient && pilot != source && hub.pilot_live()) {
      return std::string(to_string(hub.kind_of(pilot))) +
             " is flying: ROS is refused until it lets go";
    }
    return "hold the deadman: publish Joy with button 0 held (at 10 Hz or more) first";
  }

  void start_arm(Answer a) {
    if (!hub.connected_to_drone()) return answer(a, false, "the drone has not answered yet");
    if (hub.pilot() != source || !hub.pilot_live()) return answer(a, false, not_flying_reason());
    begin(true, std::move(a));
  }

  void start_disarm(Answer a) {
    if (!hub.connected_to_drone()) {
      if (const auto o = arm.cancel("superseded by a disarm request"))
        answer(arm_answer, false, o->text);
      return answer(a, false, "the drone has not answered yet");
    }
    begin(false, std::move(a));
  }

  void begin(bool arming, Answer a) {
    if (const auto superseded = arm.request(arming, hub.now()))
      answer(arm_answer, false, superseded->text);
    arm_answer = std::move(a);
  }

  void raw_loop() {
    for (;;) {
      std::shared_ptr<const ground::MjpegFrame> frame;
      {
        std::unique_lock lock(raw_mutex);
        raw_cv.wait(lock, [&] { return raw_stop || raw_next; });
        if (raw_stop) return;
        frame.swap(raw_next);
      }
      jpeg::Image image;
      if (!jpeg::decode(frame->jpeg.data(), frame->jpeg.size(), image)) continue;
      node->publish_raw(image.width, image.height, std::move(image.rgb),
                        age_s(frame->capture_us != 0 ? frame->capture_us : ports::monotonic_us()));
      count([](RosStats& st) { ++st.raw_published; });
    }
  }
};

RosFrontend::RosFrontend(ground::Hub& hub, asio::io_context& io, RosSettings settings)
    : impl_(std::make_unique<Impl>(hub, io, std::move(settings))) {
  Impl& d = *impl_;
  ros_node::Handlers h;
  h.joy = [&d](const std::vector<float>& axes, const std::vector<int>& buttons) {
    d.on_joy(axes, buttons);
  };
  h.arm = [&d] { return d.serve([&d](Answer a) { d.start_arm(std::move(a)); }); };
  h.disarm = [&d] { return d.serve([&d](Answer a) { d.start_disarm(std::move(a)); }); };
  h.kill = [&d] {
    return d.serve([&d](Answer a) {
      d.hub.kill(d.source);
      if (const auto o = d.arm.cancel("kill sent")) Impl::answer(d.arm_answer, false, o->text);
      Impl::answer(a, true, "kill sent (0.5 s): the motors stop");
    });
  };
  h.list_params = [&d] {
    return d.serve([&d](Answer a) {
      if (d.hub.list_params())
        Impl::answer(a, true, "listing: the values follow on param/value");
      else
        Impl::answer(a, false, "the drone has not answered yet");
    });
  };
  h.get_param = [&d](const std::string& name) {
    asio::post(d.io, [&d, name] { d.hub.get_param(name); });
  };
  h.set_param = [&d](const std::string& name, const std::string& value) {
    d.on_set_param(name, value);
  };
  d.source = hub.open_source(ground::SourceKind::kRos);
  d.node = std::make_unique<ros_node::RosNode>(d.s, std::move(h));  // throws without a master
  d.raw_thread = std::thread([&d] { d.raw_loop(); });
  hub.add_listener(this);
}

RosFrontend::~RosFrontend() {
  Impl& d = *impl_;
  d.hub.remove_listener(this);
  {
    std::lock_guard lock(d.raw_mutex);
    d.raw_stop = true;
  }
  d.raw_cv.notify_all();
  if (d.raw_thread.joinable()) d.raw_thread.join();
  if (d.arm.cancel("the ground station is stopping"))
    Impl::answer(d.arm_answer, false, "the ground station is stopping");
  d.node.reset();  // its spinner stops: no more calls into the hub
  d.hub.close_source(d.source);
}

void RosFrontend::on_telemetry(const ReceivedTelemetry& r) {
  Impl& d = *impl_;
  if (const auto o = d.arm.update(r.message.flight, d.hub.now()))
    Impl::answer(d.arm_answer, o->ok, o->text);
  // Stamped with the drone's send time on the hub's clock when that is known, else the arrival.
  const ground::DroneClock& clock = d.hub.link().drone_clock();
  const double age = age_s(clock.valid() ? clock.to_ground_us(r.drone_us) : r.received_us);
  const ros_node::Snapshot s = to_snapshot(r.message, d.hub.link().stats());
  d.node->publish_telemetry(s, age);
  d.count([](RosStats& st) { ++st.imu_published; });
  if (r.received_us >= d.next_diagnostics_us) {
    d.next_diagnostics_us = r.received_us + 1'000'000;
    d.node->publish_diagnostics(s, to_figures(d.hub.video()), age);
  }
}

void RosFrontend::on_status_text(const link::StatusTextMessage& m) {
  impl_->node->publish_status(m.text);
}

void RosFrontend::on_param_value(const link::ParamValueMessage& v) {
  ros_node::ParamValue p;
  p.name = v.name;
  p.type = to_string(v.type);
  p.result = to_string(v.result);
  p.ok = v.result == ParamError::kOk;
  p.value = v.value;
  p.index = v.index;
  p.count = v.count;
  p.described = v.index != 0xFFFF;
  p.default_value = v.default_value;
  p.min = v.min;
  p.max = v.max;
  p.unit = v.unit;
  p.description = v.description;
  impl_->node->publish_param(p);
}

bool RosFrontend::wants_frames() const { return impl_->node->wants_frames(); }

void RosFrontend::on_frame(const std::shared_ptr<const ground::MjpegFrame>& frame) {
  Impl& d = *impl_;
  // Stamped with the camera's capture time (on the hub's clock), not the arrival.
  const ros_node::FrameInfo info{frame->frame_id, frame->as_received, frame->mcus,
                                 frame->mcus_concealed};
  d.node->publish_frame(frame->jpeg, info,
                        age_s(frame->capture_us != 0 ? frame->capture_us : ports::monotonic_us()));
  if (d.node->wants_raw()) {
    {
      std::lock_guard lock(d.raw_mutex);
      d.raw_next = frame;
    }
    d.raw_cv.notify_one();
  }
  if (frame->capture_us != 0)
    d.publish_latency.add(static_cast<std::uint64_t>(age_s(frame->capture_us) * 1e6));
  const std::uint64_t p50 = d.publish_latency.percentile(0.5),
                      p99 = d.publish_latency.percentile(0.99);
  d.count([&](RosStats& st) {
    ++st.images_published;
    st.capture_to_publish_p50_us = p50;
    st.capture_to_publish_p99_us = p99;
  });
}

RosStats RosFrontend::stats() const {
  std::lock_guard lock(impl_->stats_mutex);
  return impl_->stats;
}

}  // namespace swiftlet::ros_frontend
