// `swiftlet gcs`: the ground station process. One Boost.Asio event loop runs the HTTP server
// (UI files, MJPEG of the frames shown, telemetry JSON, the pages' WebSockets) and, on a 2 ms
// timer, the GroundStation (link client, pilot gate, parameters) and the video receiver.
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
#include "swiftlet/ground/access_token.h"
#include "swiftlet/ground/ground_link.h"
#include "swiftlet/ground/ground_station.h"
#include "swiftlet/ground/http_server.h"
#include "swiftlet/ground/video_receiver.h"
#include "swiftlet/sim/realtime_drone.h"
#include "swiftlet/video/video_streamer.h"
#include "udp_socket.h"

#ifndef SWIFTLET_WEB_DIR
#define SWIFTLET_WEB_DIR "web"
#endif

namespace swiftlet::cli {

namespace {

namespace asio = boost::asio;

struct GcsOptions {
  std::string drone = "127.0.0.1:14650";
  std::string video;  // default: 127.0.0.1:14651 for a drone on loopback, else 0.0.0.0:14651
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
  const std::string video_at = !o.video.empty() ? o.video : drone.ipv4 == 0x7f000001 ? "127.0.0.1" : "0.0.0.0";
  if (!ports::parse_endpoint(video_at, video::kDefaultVideoPort, video_bind)) fail_with("bad --video '" + o.video + "'");
  if (!ports::parse_endpoint(o.http, 8080, http)) fail_with("bad --http '" + o.http + "'");
  // The page can arm the drone: served beyond localhost, every request needs a token.
  const bool local = http.ipv4 == 0x7f000001;
  const std::string token = local ? std::string() : ground::make_access_token();
  ground::VideoReceiverSettings vs;
  if (!ground::parse_concealment(o.concealment.c_str(), vs.concealment)) fail_with("unknown --concealment '" + o.concealment + "'");

  ports::LinkKey key{};
  std::string error;
  if (!ports::load_key(o.key, false, key, error)) fail_with(error);
  const ports::HmacAuthenticator mac(key);
  ports::PosixUdp link_udp, video_udp;
  // A drone on loopback (the simulator) is reached from loopback; a real one from any address.
  if (!link_udp.open({drone.ipv4 == 0x7f000001 ? 0x7f000001u : 0u, 0})) fail_with(link_udp.error());
  if (!video_udp.open(video_bind)) fail_with("video port: " + video_udp.error());
  ground::GroundLink link(link_udp, mac, drone, ports::host_counter_start());
  ground::VideoReceiver receiver(vs);

  asio::io_context io;
  ground::HttpServerSettings hs;
  const std::string http_text = ports::to_string(http);
  hs.address = http_text.substr(0, http_text.find(':'));
  hs.port = http.port;
  hs.token = token;
  hs.web_root = o.web;
  std::unique_ptr<ground::HttpServer> server;
  try {
    server = std::make_unique<ground::HttpServer>(io, hs);
  } catch (const std::exception& e) {
    fail_with(std::string("cannot serve on ") + o.http + ": " + e.what());
  }
  const std::string shown_host = local ? "127.0.0.1" : (http.ipv4 == 0 ? "<this machine's address>" : hs.address);
  std::cerr << "swiftlet gcs: open http://" << shown_host << ":" << server->port() << "/"
            << (token.empty() ? "" : "?token=" + token) << "  (drone " << o.drone << ", video on " << ports::to_string(video_bind)
            << "; Ctrl-C to stop)\n";
  ground::GroundStation station(link, *server, now_us);

  asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code&, int) { io.stop(); });
  const std::uint64_t t0 = now_us();
  std::uint8_t buffer[link::kMaxPacket + 1];
  asio::steady_timer timer(io);
  std::function<void()> tick = [&] {
    const std::uint64_t now = now_us();
    station.tick(&receiver);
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
            << " requests (" << s.refused << " refused, " << s.unauthorized << " without the token), "
            << link.stats().telemetry << " telemetry packets, " << station.stats().commands_sent << " commands sent, "
            << s.ws_messages << " page messages (" << station.stats().page_refused << " refused, " << s.ws_rate_limited
            << " over the rate)\n";
}

}  // namespace

void add_gcs_command(CLI::App& app) {
  auto o = std::make_shared<GcsOptions>();
  CLI::App* cmd = app.add_subcommand("gcs", "the ground station: serves the web UI, video and telemetry");
  cmd->add_option("--drone", o->drone, "the drone's link address (ip[:port], default 127.0.0.1:14650)");
  cmd->add_option("--video", o->video, "where to receive the video (ip[:port]; default port 14651 on 127.0.0.1 for a simulator, on all addresses for a real drone)");
  cmd->add_option("--http", o->http, "where to serve the UI (default 127.0.0.1:8080; on any other address every request needs the token printed at start)");
  cmd->add_option("--web", o->web, "folder of the web UI")->check(CLI::ExistingDirectory);
  cmd->add_option("--key", o->key, "link key file (default ~/.config/swiftlet/link.key)");
  cmd->add_option("--concealment", o->concealment, "paper, previous or motion (default)");
  cmd->add_option("--quality", o->quality, "JPEG quality of the MJPEG stream")->check(CLI::Range(10, 95));
  cmd->add_option("--seconds", o->seconds, "stop after S seconds (default: Ctrl-C)")->check(CLI::Range(0.0, 1e7));
  cmd->callback(guarded([o] { run_gcs(*o); }));
}

}  // namespace swiftlet::cli
