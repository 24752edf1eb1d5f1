// Private to the HTTP server: one page's WebSocket (after HttpSession saw the upgrade request).
#pragma once

#include <chrono>
#include <deque>
#include <memory>
#include <string>

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "http_server_state.h"

namespace swiftlet::ground {

class WebSocketSession : public std::enable_shared_from_this<WebSocketSession> {
 public:
  WebSocketSession(boost::beast::tcp_stream stream, ConnectionSlot slot);
  void accept(boost::beast::http::request<boost::beast::http::empty_body> request);

  void offer_telemetry(const std::shared_ptr<const std::string>& json);
  void enqueue(std::shared_ptr<const std::string> text);
  void close();
  WebClientId id() const { return id_; }

 private:
  using Clock = std::chrono::steady_clock;
  void read();
  void on_message();
  bool take_token();  // the per-client rate limit (token bucket)
  void write_next();
  bool stalled() const;

  HttpServer::State& server() const { return slot_.server(); }

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  ConnectionSlot slot_;
  boost::beast::flat_buffer in_;
  std::deque<std::shared_ptr<const std::string>> queue_;
  std::deque<std::shared_ptr<const std::string>> telemetry_;  // snapshots not yet written
  std::shared_ptr<const std::string> writing_;
  Clock::time_point write_start_{}, last_refill_{};
  double tokens_ = 0.0;
  WebClientId id_ = 0;
  bool open_ = false, closed_ = false;
};

}  // namespace swiftlet::ground
