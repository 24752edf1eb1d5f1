// The ground station's HTTP side (Boost.Beast on the caller's io_context, one thread): the web
// UI's static files (through resolve_static_target's traversal guard), an MJPEG stream of the
// frames shown (multipart/x-mixed-replace for an <img>), and the latest telemetry as JSON.
// Backpressure per client: a frame is written to an MJPEG client only when its previous frame
// has gone out; a slow client skips frames and never delays the others or the caller.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>

namespace swiftlet::ground {

struct HttpServerSettings {
  std::string address = "127.0.0.1";  // localhost by default
  std::uint16_t port = 8080;          // 0: any free port (tests)
  std::string web_root;               // folder of index.html and the page's files
};

struct HttpServerStats {
  std::uint64_t requests = 0;
  std::uint64_t refused = 0;        // 400 (bad target), 404, 405, malformed requests
  std::uint64_t frames_sent = 0;    // MJPEG parts written, all clients
  std::uint64_t frames_skipped = 0; // not written: that client was still busy with the last
  std::size_t mjpeg_clients = 0;
};

class HttpServer {
 public:
  // Binds and starts accepting; throws boost::system::system_error when it cannot bind.
  HttpServer(boost::asio::io_context& io, HttpServerSettings settings);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  std::uint16_t port() const;
  // Sends one JPEG to every MJPEG client that is ready for it.
  void publish_frame(std::shared_ptr<const std::vector<std::uint8_t>> jpeg);
  void set_telemetry(std::string json);
  HttpServerStats stats() const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace swiftlet::ground
