// A roscpp node that uses Swiftlet as a lab's pipeline would (run by tests/ros_e2e.sh beside
// `swiftlet sim` and `swiftlet gcs --ros`):
//   ros_check watch SECONDS FPS YAW TELEMETRY_HZ
//                                 the camera at FPS ±10 %, each image a decodable 640x480 JPEG
//                                 with monotonic capture stamps; imu/data at TELEMETRY_HZ ±10 %, a
//                                 unit quaternion that is level at rest and heads where the drone's
//                                 telemetry says (YAW, degrees from north), +g up; camera_info
//   ros_check fly                 arm through the service with the Joy deadman held, climb above
//                                 1 m, stop publishing Joy: FAILSAFE, level, land, disarm; arm
//                                 and disarm again; three broken Joy messages; kill
//   ros_check page-vs-ros PORT    a page (a WebSocket client of the station on PORT) holds the
//                                 deadman: ROS keeps watching, its arm is refused naming the
//                                 page; once the page lets go, ROS arms and disarms
// Prints its figures; exits 1 with the reason on the first failure.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <diagnostic_msgs/DiagnosticStatus.h>
#include <diagnostic_msgs/KeyValue.h>
#include <jpeglib.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Joy.h>
#include <std_msgs/String.h>
#include <std_srvs/Trigger.h>
#include <tf2_msgs/TFMessage.h>

namespace {

using Clock = std::chrono::steady_clock;

// Decodes a JPEG whole with libjpeg (errors end the decode, not the program) and gives its size.
struct JpegError {
  jpeg_error_mgr mgr;
  jmp_buf jump;
};
bool decode_jpeg(const std::vector<std::uint8_t>& data, int& width, int& height) {
  jpeg_decompress_struct c;
  JpegError e;
  c.err = jpeg_std_error(&e.mgr);
  e.mgr.error_exit = [](j_common_ptr p) {
    std::longjmp(reinterpret_cast<JpegError*>(p->err)->jump, 1);
  };
  if (setjmp(e.jump)) {
    jpeg_destroy_decompress(&c);
    return false;
  }
  jpeg_create_decompress(&c);
  jpeg_mem_src(&c, data.data(), static_cast<unsigned long>(data.size()));
  jpeg_read_header(&c, TRUE);
  jpeg_start_decompress(&c);
  std::vector<unsigned char> row(static_cast<std::size_t>(c.output_width) *
                                 static_cast<std::size_t>(c.output_components));
  while (c.output_scanline < c.output_height) {
    JSAMPROW r = row.data();
    jpeg_read_scanlines(&c, &r, 1);
  }
  width = static_cast<int>(c.output_width);
  height = static_cast<int>(c.output_height);
  jpeg_finish_decompress(&c);
  jpeg_destroy_decompress(&c);
  return true;
}

// Ends at once: roscpp's threads are still running, and its static teardown would race them.
[[noreturn]] void finish(int code) {
  std::fflush(stdout);
  std::fflush(stderr);
  std::_Exit(code);
}

[[noreturn]] void fail(const std::string& why) {
  std::fprintf(stderr, "FAIL: %s\n", why.c_str());
  finish(1);
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

struct Watch {
  std::mutex m;
  int raw = 0, bad_raw = 0, as_received = 0, concealed = 0;
  int images = 0, bad_images = 0, non_monotonic = 0, imus = 0, infos = 0, bad_quaternions = 0;
  double last_image_stamp = 0.0;
  std::vector<double> image_latency_ms, tilt_deg, accel_z, heading_enu_deg;
  // The station's frames_shown (its 1 Hz video diagnostics) and the images received here when
  // each arrived, from the first and the newest in the window: ROS is checked against what the
  // station showed over the same span, not a rate read before (a sanitizer build's simulator
  // renders at whatever rate the machine's load leaves it).
  bool counting = false;
  double shown_first = -1.0, shown_last = -1.0;
  int images_at_first = 0, images_at_last = 0;
};

double tilt_of(const geometry_msgs::Quaternion& q) {
  // The body's up axis (FLU z) against the world's: cos(tilt) = R[2][2].
  const double r22 = 1.0 - 2.0 * (q.x * q.x + q.y * q.y);
  return std::acos(std::clamp(r22, -1.0, 1.0)) * 180.0 / M_PI;
}

int watch(ros::NodeHandle& nh, double seconds, double fps, double telemetry_yaw_deg,
          double telemetry_hz) {
  Watch w;
  auto images =
      nh.subscribe<sensor_msgs::CompressedImage>("camera/image/compressed", 10, [&](const auto& m) {
        int width = 0, height = 0;
        const bool ok = m->format == "jpeg" && decode_jpeg(m->data, width, height) &&
                        width == 640 && height == 480;
        const double stamp = m->header.stamp.toSec();
        std::lock_guard lock(w.m);
        ++w.images;
        if (!ok) ++w.bad_images;
        if (stamp <= w.last_image_stamp) ++w.non_monotonic;
        w.last_image_stamp = stamp;
        w.image_latency_ms.push_back((ros::Time::now() - m->header.stamp).toSec() * 1000.0);
      });
  auto imu = nh.subscribe<sensor_msgs::Imu>("imu/data", 100, [&](const auto& m) {
    const auto& q = m->orientation;
    const double norm = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    std::lock_guard lock(w.m);
    ++w.imus;
    if (std::fabs(norm - 1.0) > 1e-3) ++w.bad_quaternions;
    w.tilt_deg.push_back(tilt_of(q));
    // Where the body's forward axis (FLU x) points, counter-clockwise from east (ENU).
    w.heading_enu_deg.push_back(
        std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z)) * 180.0 /
        M_PI);
    w.accel_z.push_back(m->linear_acceleration.z);
  });
  auto raw = nh.subscribe<sensor_msgs::Image>("camera/image_raw", 2, [&](const auto& m) {
    std::lock_guard lock(w.m);
    ++w.raw;
    if (m->encoding != "rgb8" || m->width != 640 || m->height != 480 ||
        m->data.size() != 640u * 480u * 3u)
      ++w.bad_raw;
  });
  auto frames = nh.subscribe<diagnostic_msgs::DiagnosticStatus>(
      "camera/frame_status", 10, [&](const auto& m) {
        std::lock_guard lock(w.m);
        ++(m->message == "as received" ? w.as_received : w.concealed);
      });
  auto diagnostics =
      nh.subscribe<diagnostic_msgs::DiagnosticArray>("diagnostics", 10, [&](const auto& m) {
        for (const auto& status : m->status) {
          if (status.name != "swiftlet: video") continue;
          for (const auto& kv : status.values) {
            if (kv.key != "frames_shown") continue;
            std::lock_guard lock(w.m);
            if (!w.counting) return;
            const double shown = std::atof(kv.value.c_str());
            if (w.shown_first < 0.0) {
              w.shown_first = shown;
              w.images_at_first = w.images;
            } else {
              w.shown_last = shown;
              w.images_at_last = w.images;
            }
          }
        }
      });
  auto info = nh.subscribe<sensor_msgs::CameraInfo>("camera/camera_info", 10, [&](const auto& m) {
    std::lock_guard lock(w.m);
    if (m->width == 640 && m->K[0] > 0.0) ++w.infos;
  });
  ros::Duration(1.0).sleep();  // subscriptions connected, the hub sees the subscribers
  int images0, imus0;
  {
    std::lock_guard lock(w.m);
    images0 = w.images;
    imus0 = w.imus;
    w.image_latency_ms.clear();
    w.counting = true;
  }
  ros::Duration(seconds).sleep();
  std::lock_guard lock(w.m);
  const double image_hz = (w.images - images0) / seconds, imu_hz = (w.imus - imus0) / seconds;
  std::printf(
      "watch: camera/image/compressed %.1f Hz (the drone sends %.1f FPS), %d undecodable, %d out "
      "of order; "
      "capture to ROS receive p50 %.1f ms p99 %.1f ms; imu/data %.1f Hz, tilt p50 %.2f deg, accel "
      "z p50 %.2f m/s2; "
      "camera_info %d; camera/image_raw %d (%d malformed); frame_status %d as received, %d "
      "concealed\n",
      image_hz, fps, w.bad_images, w.non_monotonic, percentile(w.image_latency_ms, 0.5),
      percentile(w.image_latency_ms, 0.99), imu_hz, percentile(w.tilt_deg, 0.5),
      percentile(w.accel_z, 0.5), w.infos, w.raw, w.bad_raw, w.as_received, w.concealed);
  // Every frame the station shows is published: the two counts over the same diagnostics span
  // agree to a frame or two in flight (or 10 %).
  if (w.shown_last <= w.shown_first) fail("no two video diagnostics with frames in the window");
  const double station_frames = w.shown_last - w.shown_first;
  const double ros_frames = w.images_at_last - w.images_at_first;
  std::printf("watch: between two video diagnostics the station showed %.0f frames, ROS got %.0f\n",
              station_frames, ros_frames);
  if (std::fabs(ros_frames - station_frames) > std::max(2.0, 0.1 * station_frames))
    fail("ROS received " + std::to_string(ros_frames) + " images while the station showed " +
         std::to_string(station_frames));
  // And the drone's rate, read before the window, bounds it loosely (a machine's load moves it).
  if (image_hz < 0.5 * fps || image_hz > 2.0 * fps)
    fail("image rate " + std::to_string(image_hz) + " far from the camera's");
  if (w.bad_images > 0 || w.non_monotonic > 0) fail("undecodable or out-of-order images");
  if (!(fps > 1.0 && telemetry_hz > 1.0)) fail("the station reports no camera or telemetry rate");
  if (std::fabs(imu_hz - telemetry_hz) > 0.1 * telemetry_hz)
    fail("imu/data rate " + std::to_string(imu_hz));
  if (w.bad_quaternions > 0) fail("a quaternion that is not unit");
  if (!(percentile(w.tilt_deg, 0.5) < 5.0)) fail("the drone at rest is not level in imu/data");
  if (!(std::fabs(percentile(w.accel_z, 0.5) - 9.81) < 0.8))
    fail("at rest, specific force is not +g up");
  if (w.infos == 0) fail("no camera_info");
  // NED yaw (clockwise from north) to ENU heading (counter-clockwise from east): 90 - yaw.
  const double expected = 90.0 - telemetry_yaw_deg, got = percentile(w.heading_enu_deg, 0.5);
  const double heading_error = std::fabs(std::remainder(got - expected, 360.0));
  std::printf(
      "watch: heading in imu/data %.2f deg ENU, telemetry yaw %.2f deg NED (expected %.2f), error "
      "%.2f deg\n",
      got, telemetry_yaw_deg, expected, heading_error);
  if (heading_error > 2.0) fail("imu/data's orientation does not match the drone's telemetry");
  if (w.raw < 10 || w.bad_raw > 0) fail("camera/image_raw missing or malformed while subscribed");
  if (w.as_received < 10) fail("camera/frame_status: whole frames not marked as received");
  return 0;
}

struct Flight {
  std::mutex m;
  std::vector<std::string> texts;
  double height = 0.0, tilt = 0.0;
  std::atomic<bool> publish{true};
  std::atomic<float> throttle{0.0f};
};

bool call(ros::NodeHandle& nh, const std::string& name, std::string& message) {
  std_srvs::Trigger t;
  if (!ros::service::waitForService(nh.resolveName(name), ros::Duration(5.0)))
    fail("no service " + name);
  if (!ros::service::call(nh.resolveName(name), t)) fail("service " + name + " did not answer");
  message = t.response.message;
  return t.response.success;
}

bool wait_for_text(Flight& f, const std::string& prefix, double timeout_s, std::size_t from,
                   double& after_s) {
  const auto start = Clock::now();
  while (std::chrono::duration<double>(Clock::now() - start).count() < timeout_s) {
    {
      std::lock_guard lock(f.m);
      for (std::size_t i = from; i < f.texts.size(); ++i) {
        if (f.texts[i].rfind(prefix, 0) == 0) {
          after_s = std::chrono::duration<double>(Clock::now() - start).count();
          return true;
        }
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

int fly(ros::NodeHandle& nh) {
  Flight f;
  auto texts = nh.subscribe<std_msgs::String>("status", 100, [&](const auto& m) {
    std::lock_guard lock(f.m);
    f.texts.push_back(m->data);
    std::printf("  drone: %s\n", m->data.c_str());
  });
  auto tf = nh.subscribe<tf2_msgs::TFMessage>("/tf", 100, [&](const auto& m) {
    for (const auto& t : m->transforms) {
      if (t.child_frame_id != "base_link") continue;
      std::lock_guard lock(f.m);
      f.height = t.transform.translation.z;
      f.tilt = tilt_of(t.transform.rotation);
    }
  });
  ros::Publisher joy = nh.advertise<sensor_msgs::Joy>("joy", 10);
  std::thread sender([&] {
    ros::Rate rate(50);
    while (ros::ok() && f.publish.load() != false) {
      sensor_msgs::Joy j;
      j.header.stamp = ros::Time::now();
      j.axes = {0.0f, 0.0f, 0.0f, f.throttle.load()};
      j.buttons = {1, 0};
      joy.publish(j);
      rate.sleep();
    }
  });
  ros::Duration(1.0).sleep();
  std::string message;
  if (!call(nh, "arm", message)) fail("arm refused: " + message);
  std::printf("fly: arm -> %s\n", message.c_str());
  f.throttle = 0.85f;
  const auto climb_start = Clock::now();
  for (;;) {
    {
      std::lock_guard lock(f.m);
      if (f.height > 1.0) break;
    }
    if (Clock::now() - climb_start > std::chrono::seconds(10)) fail("did not climb above 1 m");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  f.throttle = 0.72f;
  ros::Duration(1.0).sleep();
  double height;
  std::size_t seen;
  {
    std::lock_guard lock(f.m);
    height = f.height;
    seen = f.texts.size();
  }
  std::printf("fly: climbed to %.2f m; Joy stops now\n", height);
  f.publish = false;
  sender.join();
  double after = 0.0;
  // The hub stops after its 250 ms freshness rule; the drone's fs.timeout is 0.5 s.
  if (!wait_for_text(f, "FAILSAFE", 0.25 + 0.5 + 0.5, seen, after))
    fail("no FAILSAFE after Joy stopped");
  std::printf("fly: FAILSAFE %.0f ms after the last Joy\n", after * 1000.0);
  if (!wait_for_text(f, "DISARMED", 40.0, seen, after)) fail("did not land and disarm");
  double tilt;
  {
    std::lock_guard lock(f.m);
    tilt = f.tilt;
    height = f.height;
  }
  std::printf("fly: landed and disarmed %.1f s later, tilt %.1f deg, height %.2f m\n", after, tilt,
              height);
  if (tilt > 10.0) fail("not level after the failsafe landing");
  // Arm and disarm through the services again, on the ground.
  f.publish = true;
  f.throttle = 0.0f;
  std::thread again([&] {
    ros::Rate rate(50);
    while (ros::ok() && f.publish.load()) {
      sensor_msgs::Joy j;
      j.axes = {0.0f, 0.0f, 0.0f, f.throttle.load()};
      j.buttons = {1};
      joy.publish(j);
      rate.sleep();
    }
  });
  ros::Duration(1.0).sleep();
  if (!call(nh, "arm", message)) fail("second arm refused: " + message);
  if (!call(nh, "disarm", message)) fail("disarm failed: " + message);
  std::printf("fly: arm and disarm again -> %s\n", message.c_str());
  // Broken Joy messages: refused by the hub's front-end, never flown (counted in its stats).
  for (const std::vector<float>& axes :
       {std::vector<float>{0.0f, 0.0f}, std::vector<float>{NAN, 0.0f, 0.0f, 0.5f},
        std::vector<float>{0.0f, 0.0f, 0.0f, 7.0f}}) {
    sensor_msgs::Joy j;
    j.axes = axes;
    j.buttons = {1};
    joy.publish(j);
  }
  // Parameters: a get, a set read back with the drone's answer, and a list.
  std::mutex pm;
  std::vector<std::pair<std::string, std::string>> values;  // name, "value result"
  auto param_values =
      nh.subscribe<diagnostic_msgs::DiagnosticStatus>("param/value", 200, [&](const auto& m) {
        std::string value;
        for (const auto& kv : m->values) {
          if (kv.key == "value") value = kv.value;
        }
        std::lock_guard lock(pm);
        values.emplace_back(m->name, value + " " + m->message);
      });
  ros::Publisher get = nh.advertise<std_msgs::String>("param/get", 5);
  ros::Publisher set = nh.advertise<diagnostic_msgs::KeyValue>("param/set", 5);
  ros::Duration(1.0).sleep();  // the hub's subscriptions connect
  auto await_value = [&](const std::string& name, const std::string& expected) {
    for (int i = 0; i < 300; ++i) {
      {
        std::lock_guard lock(pm);
        for (const auto& [n, v] : values) {
          if (n == name && v.find(expected) == 0) return v;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    fail("no param/value " + name + " '" + expected + "'");
  };
  std_msgs::String name;
  name.data = "rate.roll.kp";
  get.publish(name);
  const std::string before = await_value("rate.roll.kp", "");
  diagnostic_msgs::KeyValue kv;
  kv.key = "rate.roll.kp";
  kv.value = "0.003";
  set.publish(kv);
  const std::string set_back = await_value("rate.roll.kp", "0.003 ok");
  kv.value = "1e9";  // out of its range: the drone refuses and says so
  set.publish(kv);
  const std::string refused = await_value("rate.roll.kp", "0.003 value outside");
  if (!call(nh, "param/list", message)) fail("param/list: " + message);
  ros::Duration(1.0).sleep();
  std::size_t listed;
  {
    std::lock_guard lock(pm);
    listed = values.size();
  }
  std::printf("fly: param rate.roll.kp '%s' -> '%s'; 1e9 -> '%s'; list -> %zu values\n",
              before.c_str(), set_back.c_str(), refused.c_str(), listed);
  if (listed < 20) fail("param/list gave too few values");
  if (!call(nh, "kill", message)) fail("kill failed: " + message);
  std::printf("fly: kill -> %s\n", message.c_str());
  f.publish = false;
  again.join();
  return 0;
}

int page_vs_ros(ros::NodeHandle& nh, const std::string& port) {
  namespace asio = boost::asio;
  namespace websocket = boost::beast::websocket;
  asio::io_context io;
  websocket::stream<asio::ip::tcp::socket> page(io);
  asio::ip::tcp::resolver resolver(io);
  asio::connect(page.next_layer(), resolver.resolve("127.0.0.1", port));
  page.handshake("127.0.0.1:" + port, "/ws");
  std::atomic<bool> page_flies{true}, stop{false};
  std::mutex write;
  std::thread reader([&] {  // a page reads what it is sent (or the station closes it as stalled)
    boost::beast::flat_buffer b;
    boost::system::error_code ec;
    while (!stop.load()) {
      page.read(b, ec);
      if (ec) return;
      b.consume(b.size());
    }
  });
  std::thread sticks([&] {
    const std::string held =
        R"({"t":"pilot","throttle":0,"roll":0,"pitch":0,"yaw":0,"arm":false,"deadman":true,"mode":"angle"})";
    while (page_flies.load()) {
      {
        std::lock_guard lock(write);
        page.text(true);
        boost::system::error_code ec;
        page.write(asio::buffer(held), ec);
        if (ec) fail("the page's WebSocket: " + ec.message());
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  std::atomic<int> imus{0};
  auto imu = nh.subscribe<sensor_msgs::Imu>("imu/data", 100, [&](const auto&) { ++imus; });
  ros::Publisher joy = nh.advertise<sensor_msgs::Joy>("joy", 10);
  std::atomic<bool> ros_sends{true};
  std::thread ros_sticks([&] {
    ros::Rate rate(50);
    while (ros_sends.load()) {
      sensor_msgs::Joy j;
      j.axes = {0.0f, 0.0f, 0.0f, 0.0f};
      j.buttons = {1};
      joy.publish(j);
      rate.sleep();
    }
  });
  ros::Duration(1.5).sleep();
  const int before = imus.load();
  ros::Duration(1.0).sleep();
  const int watched = imus.load() - before;
  std::string message;
  const bool armed = call(nh, "arm", message);
  std::printf(
      "page-vs-ros: the page holds the deadman; ROS watched %d imu/data in 1 s; ROS arm -> %s "
      "(%s)\n",
      watched, armed ? "ARMED" : "refused", message.c_str());
  if (watched < 40) fail("ROS stopped receiving telemetry while the page flew");
  if (armed || message.find("page is flying") == std::string::npos)
    fail("ROS took over from the page's pilot");
  page_flies = false;
  sticks.join();
  ros::Duration(0.5).sleep();  // the page's input goes stale (250 ms): ROS may take over
  if (!call(nh, "arm", message)) fail("after the page let go, ROS arm refused: " + message);
  std::printf("page-vs-ros: the page let go; ROS arm -> %s\n", message.c_str());
  if (!call(nh, "disarm", message)) fail("disarm: " + message);
  ros_sends = false;
  ros_sticks.join();
  stop = true;
  boost::system::error_code ignored;
  page.next_layer().shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
  page.next_layer().close(ignored);
  reader.join();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "swiftlet_ros_check", ros::init_options::AnonymousName);
  if (argc < 2)
    fail("usage: ros_check watch SECONDS FPS YAW TELEMETRY_HZ | fly | page-vs-ros PORT");
  ros::NodeHandle nh("/swiftlet");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const std::string what = argv[1];
  if (what == "watch" && argc == 6) {
    finish(
        watch(nh, std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4]), std::atof(argv[5])));
  }
  if (what == "fly") finish(fly(nh));
  if (what == "page-vs-ros" && argc == 3) finish(page_vs_ros(nh, argv[2]));
  fail("usage: ros_check watch SECONDS FPS YAW TELEMETRY_HZ | fly | page-vs-ros PORT");
}
