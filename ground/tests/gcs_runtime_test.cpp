// The whole ground station process (GcsRuntime) on loopback, with a page flying it and a fake
// drone counting its commands: a flood of forged video on the video port, VGA frames as fast as
// one thread can send them and frames claiming 65520 x 128, must not move the 50 Hz command rate
// (it once halved it and stalled it for up to 2 s, and the drone failed safe).
#include "swiftlet/ground/gcs_runtime.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <gtest/gtest.h>

#include "monotonic_clock.h"
#include "swiftlet/testing/test_link.h"
#include "video_test_support.h"

namespace swiftlet::ground {
namespace {

namespace asio = boost::asio;
namespace websocket = boost::beast::websocket;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

class GcsRuntimeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(drone_.open({0x7f000001, 0})) << drone_.error();
    web_ = std::filesystem::path(::testing::TempDir()) /
           ("swiftlet-gcs-web-" + std::to_string(::getpid()));
    std::filesystem::create_directories(web_);
    std::ofstream(web_ / "index.html") << "<h1>swiftlet</h1>";
    GcsSettings s;
    s.drone = drone_.local();
    s.video_bind = {0x7f000001, 0};
    s.http.port = 0;
    s.http.web_root = web_.string();
    gcs_ = std::make_unique<GcsRuntime>(mac_, s);
    runner_ = std::thread([this] { gcs_->run(); });
    drone_thread_ = std::thread([this] { count_commands(); });
  }
  void TearDown() override {
    done_ = true;
    if (page_thread_.joinable()) page_thread_.join();
    drone_thread_.join();
    gcs_->stop();
    runner_.join();
    gcs_.reset();
    std::error_code ignored;
    std::filesystem::remove_all(web_, ignored);
  }
  // The drone's own clock: far from the station's (another machine, booted at another time).
  static std::uint32_t drone_clock_us() {
    return static_cast<std::uint32_t>(ports::monotonic_us() - 7'000'000'123ull);
  }
  // The drone's side: a hello is answered with a heartbeat naming the drone's session (so the
  // station connects), and a heartbeat stamped with its clock goes out every 20 ms (as its
  // telemetry would); every command datagram is counted.
  void count_commands() {
    std::uint8_t buf[link::kMaxPacket + 1], out[link::kMaxPacket];
    link::PacketSealer sealer(mac_, 0, link::kDroneSender, true);
    sealer.set_session(0x5E55A001u);
    hal::Endpoint ground;
    auto next_beat = Clock::now();
    while (!done_) {
      drone_.wait_readable(5);
      hal::Endpoint from;
      bool hello = false;
      for (std::size_t n; (n = drone_.receive(buf, sizeof buf - 1, from)) != hal::kNoDatagram;) {
        link::Header h;
        if (link::parse_header(buf, n, h) != link::LinkError::kOk) continue;
        if (h.type == link::MessageType::kCommand) ++commands_;
        if (h.type == link::MessageType::kHeartbeat && h.session == 0) hello = true;
        ground = from;
      }
      if (ground.valid() && (hello || Clock::now() >= next_beat)) {
        std::uint8_t payload[8];
        const std::size_t p = link::encode(link::HeartbeatMessage{}, payload, sizeof payload);
        const std::size_t size = sealer.seal(link::MessageType::kHeartbeat, payload, p,
                                             drone_clock_us(), out, sizeof out);
        drone_.send(ground, out, size);
        next_beat = Clock::now() + 20ms;
      }
    }
  }
  // A page holding the deadman, sending its sticks at 50 Hz.
  void fly_from_a_page() {
    page_thread_ = std::thread([this] {
      asio::io_context io;
      websocket::stream<asio::ip::tcp::socket> ws(io);
      ws.next_layer().connect({asio::ip::make_address("127.0.0.1"), gcs_->http_port()});
      ws.handshake("127.0.0.1", "/ws");
      ws.text(true);
      const std::string input =
          R"({"t":"pilot","throttle":0.2,"roll":0,"pitch":0,"yaw":0,"arm":false,"deadman":true,"mode":"angle"})";
      ws.next_layer().non_blocking(false);
      auto next = Clock::now();
      while (!done_) {
        ws.write(asio::buffer(input));
        next += 20ms;
        std::this_thread::sleep_until(next);
        // Whatever the station sends down is left unread: the server skips stale telemetry.
      }
      boost::system::error_code ignored;
      ws.next_layer().close(ignored);
    });
  }
  double command_rate_over(std::chrono::milliseconds window) {
    const int before = commands_.load();
    const auto start = Clock::now();
    std::this_thread::sleep_for(window);
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return (commands_.load() - before) / seconds;
  }

  testing::ToyMac mac_{3};
  ports::PosixUdp drone_;
  std::filesystem::path web_;
  std::unique_ptr<GcsRuntime> gcs_;
  std::thread runner_, drone_thread_, page_thread_;
  std::atomic<bool> done_{false};
  std::atomic<int> commands_{0};
};

TEST_F(GcsRuntimeTest, AForgedVideoFloodDoesNotMoveTheCommandRate) {
  fly_from_a_page();
  std::this_thread::sleep_for(500ms);  // the page is the pilot
  const double quiet = command_rate_over(2000ms);

  // The flood: real VGA frames under fresh IDs as fast as they go, and every fourth one a frame
  // claiming 65520 x 128 pixels.
  std::atomic<bool> flooding{true};
  std::atomic<int> frames_sent{0};
  std::thread flood([&] {
    ports::PosixUdp out;
    ASSERT_TRUE(out.open({0x7f000001, 0}));
    const auto vga = testing::panning_jpeg(3);
    const auto huge = testing::jpeg_claiming_size(65520, 128);
    for (std::uint32_t id = 1; flooding; ++id) {
      for (const auto& d : testing::datagrams_for(id % 4 == 0 ? huge : vga, id)) {
        out.send(gcs_->video_endpoint(), d.data(), d.size());
      }
      ++frames_sent;
    }
  });
  const double flooded = command_rate_over(2000ms);
  flooding = false;
  flood.join();

  const GcsStats s = gcs_->stats();
  RecordProperty("commands_per_s_quiet", std::to_string(quiet));
  RecordProperty("commands_per_s_flooded", std::to_string(flooded));
  std::printf(
      "commands: %.1f/s quiet, %.1f/s under a flood of %d forged frames (%u shown, %u of another "
      "size, "
      "%u over the decode rate)\n",
      quiet, flooded, frames_sent.load(), s.video.stats.frames_shown, s.video.decoder.wrong_size,
      s.video.stats.frames_over_rate);
  EXPECT_GE(quiet, 45.0);
  EXPECT_GE(flooded, 45.0);
  EXPECT_GE(flooded, 0.9 * quiet);
  EXPECT_GT(frames_sent.load(), 200);             // it was a flood
  EXPECT_GT(s.video.decoder.wrong_size, 0u);      // the huge ones were refused by size
  EXPECT_GT(s.video.stats.frames_over_rate, 0u);  // and the rest capped at the decode rate
  EXPECT_LE(s.video.stats.frames_shown, 2u * 60u + 8u);
  EXPECT_EQ(s.tick_errors, 0u);
}

// Nothing is re-encoded for MJPEG while no one watches.
// Camera-to-shown latency on the drone's clock: frames captured 30 ms before they are sent
// (the drone's clock, 7 000 s from the station's) are shown 30 ms plus the station's own time
// after capture; and the drone's send rate comes from frame ids and capture times.
TEST_F(GcsRuntimeTest, CaptureLatencyIsMeasuredOnTheDronesClock) {
  ports::PosixUdp out;
  ASSERT_TRUE(out.open({0x7f000001, 0}));
  std::this_thread::sleep_for(400ms);  // connected; the drone's clock learnt and handed over
  std::vector<std::vector<std::uint8_t>> frames;
  for (int id = 1; id <= 40; ++id) frames.push_back(testing::panning_jpeg(id));
  auto next = Clock::now();
  for (std::uint32_t id = 1; id <= 40; ++id) {  // 25 FPS
    const std::uint32_t captured = drone_clock_us() - 30'000;
    for (const auto& d : testing::datagrams_for(frames[id - 1], id, {}, captured))
      out.send(gcs_->video_endpoint(), d.data(), d.size());
    next += 40ms;
    std::this_thread::sleep_until(next);
  }
  const GcsStats s = gcs_->stats();
  std::printf("camera to shown p50 %.1f ms, sent %.1f FPS, %u frames shown\n",
              static_cast<double>(s.video.capture_latency_p50_us) / 1000.0, s.video.sent_fps,
              s.video.stats.frames_shown);
  EXPECT_GE(s.video.stats.frames_shown, 30u);
  EXPECT_GE(s.video.capture_latency_p50_us, 29'000u);   // short by the minimum delay only (< 1 ms)
  EXPECT_LE(s.video.capture_latency_p50_us, 130'000u);  // 30 ms + reassembly and decode, loaded
  EXPECT_GT(s.video.sent_fps, 22.0);
  EXPECT_LT(s.video.sent_fps, 26.0);
}

TEST_F(GcsRuntimeTest, FramesAreReencodedOnlyWhileAViewerWatches) {
  ports::PosixUdp out;
  ASSERT_TRUE(out.open({0x7f000001, 0}));
  auto send_frames = [&](std::uint32_t first, int count) {
    for (std::uint32_t id = first; id < first + static_cast<std::uint32_t>(count); ++id) {
      for (const auto& d :
           testing::datagrams_for(testing::panning_jpeg(static_cast<int>(id)), id)) {
        out.send(gcs_->video_endpoint(), d.data(), d.size());
      }
      std::this_thread::sleep_for(40ms);
    }
  };
  send_frames(1, 10);
  GcsStats s = gcs_->stats();
  EXPECT_GE(s.video.stats.frames_shown, 8u);
  EXPECT_EQ(s.video.frames_encoded + s.video.frames_passed, 0u);
  asio::io_context io;
  asio::ip::tcp::socket viewer(io);
  viewer.connect({asio::ip::make_address("127.0.0.1"), gcs_->http_port()});
  asio::write(viewer,
              asio::buffer(std::string("GET /video.mjpeg HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")));
  for (int i = 0; i < 200 && gcs_->stats().http.mjpeg_clients == 0; ++i)
    std::this_thread::sleep_for(5ms);
  std::this_thread::sleep_for(20ms);  // the next tick tells the video thread
  send_frames(11, 10);
  s = gcs_->stats();
  EXPECT_GE(s.video.frames_passed, 8u);  // whole frames go as the drone sent them, not re-encoded
  EXPECT_EQ(s.video.frames_encoded, 0u);
  EXPECT_GE(s.http.frames_sent + s.http.frames_skipped, 8u);
}

}  // namespace
}  // namespace swiftlet::ground
