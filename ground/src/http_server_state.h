// Private to the HTTP server: the state its sessions share (one io_context thread, no locks).
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

#include "swiftlet/ground/http_server.h"

namespace swiftlet::ground {

class HttpSession;
class WebSocketSession;

struct HttpServer::State : std::enable_shared_from_this<HttpServer::State> {
  State(boost::asio::io_context& context, HttpServerSettings s)
      : settings(std::move(s)), acceptor(context), backoff(context) {}
  void accept();
  void refuse_busy(boost::asio::ip::tcp::socket socket);

  HttpServerSettings settings;
  boost::asio::ip::tcp::acceptor acceptor;
  boost::asio::steady_timer backoff;  // between a failed accept and the next try
  HttpServerStats stats;
  WebSocketHandlers handlers;
  std::shared_ptr<const std::string> telemetry = std::make_shared<const std::string>("{}");
  std::set<std::shared_ptr<HttpSession>> mjpeg;
  std::map<WebClientId, std::shared_ptr<WebSocketSession>> sockets;
  WebClientId next_client = 1;
};

// One open connection, counted against max_connections for as long as it lives; it moves from
// the HTTP session to the WebSocket session with the socket.
class ConnectionSlot {
 public:
  explicit ConnectionSlot(std::shared_ptr<HttpServer::State> server) : server_(std::move(server)) {
    server_->stats.connections++;
  }
  ConnectionSlot(ConnectionSlot&& other) noexcept = default;
  ConnectionSlot(const ConnectionSlot&) = delete;
  ConnectionSlot& operator=(const ConnectionSlot&) = delete;
  ConnectionSlot& operator=(ConnectionSlot&&) = delete;
  ~ConnectionSlot() {
    if (server_) server_->stats.connections--;
  }
  HttpServer::State& server() const { return *server_; }

 private:
  std::shared_ptr<HttpServer::State> server_;
};

}  // namespace swiftlet::ground
