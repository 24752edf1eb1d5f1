// Private to the HTTP server: one HTTP connection — static files, telemetry JSON, the MJPEG
// stream, or the upgrade to a WebSocketSession.
#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "http_server_state.h"

namespace swiftlet::ground {

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(boost::asio::ip::tcp::socket socket, ConnectionSlot slot)
      : stream_(std::move(socket)), slot_(std::move(slot)) {}

  void start() { read(); }
  void close();
  // MJPEG: one part per frame, only when the last one has gone out.
  void offer(const std::shared_ptr<const MjpegFrame>& frame);

 private:
  using Request = boost::beast::http::request<boost::beast::http::empty_body>;
  void read();
  void handle(Request req);
  // True when the request may go on; false when it has been answered (401). A token from the
  // URL comes back in `set_cookie` for the response to set.
  bool authorize(const Request& req, std::string& set_cookie);
  template <class Body>
  void send(boost::beast::http::response<Body> response, bool keep_alive,
            const std::string& set_cookie = {});
  void error(boost::beast::http::status status, const std::string& why, unsigned version);
  void serve_file(const Request& req, const std::string& set_cookie);
  void upgrade(Request req);
  void start_mjpeg();
  void watch_close();  // an MJPEG client never sends again; a completed read means it has gone

  HttpServer::State& server() const { return slot_.server(); }
  void count_failure(const boost::beast::error_code& ec);  // a read or write that ended badly

  boost::beast::tcp_stream stream_;
  ConnectionSlot slot_;
  boost::beast::flat_buffer buffer_;
  std::optional<boost::beast::http::request_parser<boost::beast::http::empty_body>> parser_;
  std::string mjpeg_header_, part_header_;
  std::shared_ptr<const MjpegFrame> frame_;
  std::array<char, 64> sink_{};
  std::chrono::steady_clock::time_point write_start_{};
  bool writing_ = false;
  bool answered_ = false;  // a request has been answered: the next read waits idle_timeout_ms
  bool closed_ = false;
};

}  // namespace swiftlet::ground
