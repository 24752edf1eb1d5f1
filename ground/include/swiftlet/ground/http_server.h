// The ground station's web side (Boost.Beast on the caller's io_context, one thread):
// - the UI's static files (through resolve_static_target's traversal guard);
// - /video.mjpeg: the frames shown, multipart/x-mixed-replace for an <img>;
// - /api/telemetry: the latest telemetry as JSON (for scripts and tests);
// - /ws: a WebSocket per page, telemetry down, the page's messages up (handed to the caller).
// Backpressure per client, so a slow page never delays the link or the other pages:
// - an MJPEG client is sent a frame only when its previous one has gone out; others are skipped;
// - a WebSocket client is sent every telemetry snapshot: those that arrive while a write is
//   out go together in the next message, a JSON array (so the page shows the newest and its
//   recorder misses none), at most ws_telemetry_backlog (older ones skipped, counted); replies
//   (send/broadcast) queue, at most ws_max_queued, and a client that lets them pile up beyond
//   that or leaves a write unfinished for ws_stall_ms is closed.
// Safety: a request whose Host does not name this server is refused (DNS rebinding, see
// host_policy.h), and so is a WebSocket upgrade from a page of another origin (a web site open
// in the same browser must not fly the drone); messages above ws_max_message bytes close the
// socket (code 1009); messages beyond ws_rate per second are dropped and counted; when a token is
// set, every request must carry it (see access_token.h).
// Resources: a request must arrive whole within header_timeout_ms, a kept-alive connection may
// wait idle_timeout_ms for its next one, a response must be taken within write_timeout_ms; at
// most max_connections are open at once (beyond: 503 and closed); a failed accept (out of file
// descriptors) is retried after accept_backoff_ms, not at once.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <boost/asio/io_context.hpp>

#include "swiftlet/ground/host_policy.h"
#include "swiftlet/ground/mjpeg_frame.h"

namespace swiftlet::ground {

struct HttpServerSettings {
  std::string address = "127.0.0.1";  // localhost by default
  std::uint16_t port = 8080;          // 0: any free port (tests)
  std::string web_root;               // folder of index.html and the page's files
  std::string token;                  // empty: none needed (localhost only; the caller enforces)
  HostPolicy hosts;                   // the Host names answered besides the loopback ones
  std::uint64_t header_timeout_ms = 10'000;
  std::uint64_t idle_timeout_ms = 30'000;
  std::uint64_t write_timeout_ms = 30'000;
  std::size_t max_connections = 64;  // HTTP, MJPEG and WebSocket together; a page uses ~8
  std::uint64_t accept_backoff_ms = 100;
  std::size_t ws_max_message = 4096;  // bytes; the page's messages are < 300
  double ws_rate = 120.0;             // messages per second per client (the page sends 50)
  double ws_burst = 60.0;
  std::size_t ws_max_queued = 512;
  std::size_t ws_telemetry_backlog = 50;  // snapshots waiting for one page: 1 s at 50 Hz
  std::uint64_t ws_stall_ms = 3000;
};

struct HttpServerStats {
  std::uint64_t requests = 0;
  std::uint64_t refused = 0;       // 400 (bad target), 404, 405, malformed requests
  std::uint64_t unauthorized = 0;  // 401: no or wrong token
  std::uint64_t forbidden_origin = 0;
  std::uint64_t bad_host = 0;       // 403: the Host header does not name this server
  std::uint64_t timed_out = 0;      // closed: request not whole in time, idle too long, write stuck
  std::uint64_t refused_busy = 0;   // 503: max_connections already open
  std::uint64_t accept_errors = 0;  // failed accepts (each followed by accept_backoff_ms)
  std::size_t connections = 0;      // open now
  std::uint64_t frames_sent = 0;    // MJPEG parts written, all clients
  std::uint64_t frames_skipped = 0;  // not written: that client was still busy with the last
  std::size_t mjpeg_clients = 0;
  std::size_t ws_clients = 0;
  std::uint64_t ws_messages = 0;      // handed to the caller
  std::uint64_t ws_rate_limited = 0;  // dropped: over the client's rate
  std::uint64_t ws_refused = 0;       // binary messages, oversized (socket closed)
  std::uint64_t ws_telemetry_sent = 0, ws_telemetry_skipped = 0;  // snapshots
  std::uint64_t ws_telemetry_batches = 0;  // messages that carried more than one snapshot
  std::uint64_t ws_closed_slow = 0;        // queue overflow or a stalled write
  // a request or message whose handling threw: that session closed
  std::uint64_t handler_errors = 0;
};

using WebClientId = std::uint64_t;  // 1, 2, ... per WebSocket opened; never reused

struct WebSocketHandlers {
  std::function<void(WebClientId)> on_open;
  std::function<void(WebClientId, std::string_view)> on_message;  // text messages only
  std::function<void(WebClientId)> on_close;
};

class HttpServer {
 public:
  // Binds and starts accepting; throws boost::system::system_error when it cannot bind.
  HttpServer(boost::asio::io_context& io, HttpServerSettings settings);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  std::uint16_t port() const;
  void set_websocket_handlers(WebSocketHandlers handlers);
  // Sends one frame to every MJPEG client that is ready for it.
  void publish_frame(const std::shared_ptr<const MjpegFrame>& frame);
  // The newest telemetry: kept for /api/telemetry, and sent to each WebSocket client when ready.
  void publish_telemetry(const std::shared_ptr<const std::string>& json);
  // Queued text messages to one client / all clients (parameter values, errors, status texts).
  void send(WebClientId client, std::string text);
  void broadcast(const std::string& text);
  HttpServerStats stats() const;

  struct State;

 private:
  std::shared_ptr<State> state_;
};

}  // namespace swiftlet::ground
