// `swiftlet gcs`: the ground station process. One Boost.Asio event loop runs the HTTP server
// (UI files, MJPEG of the frames shown, telemetry JSON) and, on a 2 ms timer, the link client
// (signed heartbeats so the drone sends its telemetry here) and the video receiver.
// Commands from the page (WebSocket, deadman) are the next step of the ground-station issue.
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>

#include "commands.h"
#include "hmac_authenticator.h"
#include "jpeg_codec.h"
#include "key_file.h"
#include "swiftlet/ground/ground_link.h"
#include "swiftlet/ground/http_server.h"
#include "swiftlet/ground/video_receiver.h"
#include "swiftlet/sim/realtime_drone.h"
#include "swiftlet/video/video_streamer.h"
#include "telemetry_json.h"
#include "udp_socket.h"

#ifndef SWIFTLET_WEB_DIR
#define SWIFTLET_WEB_DIR "web"
#endif

namespace swiftlet::cli {

namespace {

namespace asio = boost::asio;

struct GcsOptions {
  std::string drone = "127.0.0.1:14650";
  std::string video = "127.0.0.1:14651";
  std::string http = "127.0.0.1:8080";
  std::string web = SWIFTLET_WEB_DIR;
  std::string key;
  std::string concealment = "motion";
  double seconds = 0.0;
  int quality = 80;
};

std::uint64_t now_us() { return sim::monotonic_ns() / 1000; }

void run_gcs(const GcsOptions& o) {
  hal::Endpoint drone, video_bind, http;
  if (!ports::parse_endpoint(o.drone, 14650, drone)) fail_with("bad --drone '" + o.drone + "'");
  if (!ports::parse_endpoint(o.video, video::kDefaultVideoPort, video_bind)) fail_with("bad --video '" + o.video + "'");
  if (!ports::parse_endpoint(o.http, 8080, http)) fail_with("bad --http '" + o.http + "'");
  if (http.ipv4 != 0x7f000001) {
    // The page can arm the drone: anywhere but localhost needs the token check (not built yet).
    fail_with("--http must be on 127.0.0.1 until the ground station's access token exists");
  }
  ground::VideoReceiverSettings vs;
  if (!ground::parse_concealment(o.concealment.c_str(), vs.concealment)) fail_with("unknown --concealment '" + o.concealment + "'");

  ports::LinkKey key{};
  std::string error;
  if (!ports::load_key(o.key, false, key, error)) fail_with(error);
  const ports::HmacAuthenticator mac(key);
  ports::PosixUdp link_udp, video_udp;
  if (!link_udp.open({0x7f000001, 0})) fail_with(link_udp.error());
  if (!video_udp.open(video_bind)) fail_with("video port: " + video_udp.error());
  ground::GroundLink link(link_udp, mac, drone, ports::host_counter_start());
  ground::VideoReceiver receiver(vs);

  asio::io_context io;
  ground::HttpServerSettings hs;
  hs.address = "127.0.0.1";
  hs.port = http.port;
  hs.web_root = o.web;
  std::unique_ptr<ground::HttpServer> server;
  try {
    server = std::make_unique<ground::HttpServer>(io, hs);
  } catch (const std::exception& e) {
    fail_with(std::string("cannot serve on ") + o.http + ": " + e.what());
  }
  std::cerr << "swiftlet gcs: open http://127.0.0.1:" << server->port() << "/  (drone " << o.drone
            << ", video on " << o.video << "; Ctrl-C to stop)\n";

  asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code&, int) { io.stop(); });
  const std::uint64_t t0 = now_us();
  std::uint64_t last_heartbeat = 0, last_telemetry_json = 0;
  std::uint32_t telemetry_seen = 0;
  std::uint8_t buffer[link::kMaxPacket + 1];
  asio::steady_timer timer(io);
  std::function<void()> tick = [&] {
    const std::uint64_t now = now_us();
    if (now - last_heartbeat >= 200000) {
      link.send_heartbeat(now);
      last_heartbeat = now;
    }
    link.poll();
    link.take_param_values();  // the parameter panel arrives with the WebSocket; keep the backlog empty
    link.take_status_texts();
    if (link.stats().telemetry != telemetry_seen && now - last_telemetry_json >= 20000) {
      telemetry_seen = link.stats().telemetry;
      last_telemetry_json = now;
      nlohmann::json j = telemetry_to_json(link.telemetry());
      const ground::VideoStats& v = receiver.stats();
      j["video"] = {{"frames_shown", v.frames_shown},
                    {"frames_concealed", v.frames_concealed},
                    {"frames_dropped", v.frames_dropped},
                    {"concealed_percent", v.concealed_percent()},
                    {"latency_p50_ms", static_cast<double>(receiver.latency_percentile_us(0.5)) / 1000.0}};
      server->publish_telemetry(std::make_shared<const std::string>(j.dump()));
    }
    hal::Endpoint from;
    for (std::size_t n; (n = video_udp.receive(buffer, sizeof buffer - 1, from)) > 0;) {
      receiver.on_datagram(buffer, n, now_us());
    }
    if (receiver.poll(now_us())) {
      auto jpeg = std::make_shared<const std::vector<std::uint8_t>>(
          jpeg::encode(receiver.shown().image, {o.quality, true}));
      server->publish_frame(std::move(jpeg));
    }
    if (o.seconds > 0.0 && static_cast<double>(now - t0) > o.seconds * 1e6) {
      io.stop();
      return;
    }
    timer.expires_after(std::chrono::milliseconds(2));
    timer.async_wait([&](const boost::system::error_code& ec) {
      if (!ec) tick();
    });
  };
  tick();
  io.run();
  const ground::HttpServerStats s = server->stats();
  std::cerr << "swiftlet gcs: " << receiver.stats().frames_shown << " frames shown, " << s.frames_sent
            << " MJPEG parts sent (" << s.frames_skipped << " skipped for slow clients), " << s.requests
            << " requests (" << s.refused << " refused), " << link.stats().telemetry << " telemetry packets\n";
}

}  // namespace

void add_gcs_command(CLI::App& app) {
  auto o = std::make_shared<GcsOptions>();
  CLI::App* cmd = app.add_subcommand("gcs", "the ground station: serves the web UI, video and telemetry");
  cmd->add_option("--drone", o->drone, "the drone's link address (ip[:port], default 127.0.0.1:14650)");
  cmd->add_option("--video", o->video, "where to receive the video (ip[:port], default 127.0.0.1:14651)");
  cmd->add_option("--http", o->http, "where to serve the UI (default 127.0.0.1:8080; port 0: any)");
  cmd->add_option("--web", o->web, "folder of the web UI")->check(CLI::ExistingDirectory);
  cmd->add_option("--key", o->key, "link key file (default ~/.config/swiftlet/link.key)");
  cmd->add_option("--concealment", o->concealment, "paper, previous or motion (default)");
  cmd->add_option("--quality", o->quality, "JPEG quality of the MJPEG stream")->check(CLI::Range(10, 95));
  cmd->add_option("--seconds", o->seconds, "stop after S seconds (default: Ctrl-C)")->check(CLI::Range(0.0, 1e7));
  cmd->callback(guarded([o] { run_gcs(*o); }));
}

}  // namespace swiftlet::cli
