// The ground station process (`swiftlet gcs`), as one object: the Hub that owns the drone link
// (GroundLink on a UDP socket), the HTTP/WebSocket server and the page's front-end
// (GroundStation) on one Boost.Asio thread (the caller's, in run()), and the video on a thread
// of its own (VideoService). Other front-ends (ROS, MAVLink) attach to the same hub. The hub's
// loop runs every 2 ms and does nothing heavier than JSON, so its 50 Hz command rate holds
// whatever the video port receives.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>

#include "swiftlet/ground/ground_link.h"
#include "swiftlet/ground/ground_station.h"
#include "swiftlet/ground/http_server.h"
#include "swiftlet/ground/hub.h"
#include "swiftlet/ground/video_service.h"
#include "swiftlet/link/authenticator.h"
#include "udp_socket.h"

namespace swiftlet::ground {

struct GcsSettings {
  hal::Endpoint drone{0x7f000001, 14650};
  hal::Endpoint link_bind{0x7f000001, 0};  // the link's own socket (any port)
  hal::Endpoint video_bind{0x7f000001, 14651};
  std::uint64_t counter_start = 0;  // the signing counter's start (ports::host_counter_start)
  HttpServerSettings http;
  HubSettings hub;
  VideoReceiverSettings video;
  VideoServiceSettings video_service;
  int tick_ms = 2;
  bool stop_on_signals = false;  // SIGINT and SIGTERM end run() (the CLI)
};

struct GcsStats {
  HttpServerStats http;
  HubStats hub;
  GroundStationStats station;
  GroundLinkStats link;
  VideoSummary video;
  std::uint64_t tick_errors = 0;  // a tick that threw (counted; the loop goes on)
};

class GcsRuntime {
 public:
  // Opens the sockets and binds the server; throws std::runtime_error saying which failed.
  GcsRuntime(const link::MessageAuthenticator& mac, GcsSettings settings);
  ~GcsRuntime();
  GcsRuntime(const GcsRuntime&) = delete;
  GcsRuntime& operator=(const GcsRuntime&) = delete;

  std::uint16_t http_port() const;
  // For front-ends to attach (on the event loop's thread: post to io() from another).
  Hub& hub() { return *hub_; }
  boost::asio::io_context& io() { return io_; }
  hal::Endpoint video_endpoint() const { return video_udp_.local(); }
  // Runs on the calling thread until stop() (from any thread) or `seconds` (0: no limit).
  void run(double seconds = 0.0);
  void stop();
  // Consistent figures; call from another thread while running, or after run() returns.
  GcsStats stats();

 private:
  void tick();

  GcsSettings s_;
  ports::PosixUdp link_udp_, video_udp_;
  std::unique_ptr<GroundLink> link_;
  boost::asio::io_context io_;
  std::unique_ptr<HttpServer> server_;
  std::unique_ptr<Hub> hub_;
  std::unique_ptr<GroundStation> station_;
  std::unique_ptr<VideoService> video_;
  std::unique_ptr<boost::asio::steady_timer> timer_;
  std::unique_ptr<boost::asio::signal_set> signals_;
  std::uint64_t tick_errors_ = 0;
  std::uint64_t ticks_ = 0;
  std::uint64_t stop_at_us_ = 0;
  std::atomic<bool> running_{false};
};

}  // namespace swiftlet::ground
