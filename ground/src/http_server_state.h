// Private to the HTTP server: the state its sessions share (one io_context thread, no locks).
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>

#include <boost/asio/ip/tcp.hpp>

#include "swiftlet/ground/http_server.h"

namespace swiftlet::ground {

class HttpSession;
class WebSocketSession;

struct HttpServer::State : std::enable_shared_from_this<HttpServer::State> {
  State(boost::asio::io_context& context, HttpServerSettings s) : settings(std::move(s)), acceptor(context) {}
  void accept();

  HttpServerSettings settings;
  boost::asio::ip::tcp::acceptor acceptor;
  HttpServerStats stats;
  WebSocketHandlers handlers;
  std::shared_ptr<const std::string> telemetry = std::make_shared<const std::string>("{}");
  std::set<std::shared_ptr<HttpSession>> mjpeg;
  std::map<WebClientId, std::shared_ptr<WebSocketSession>> sockets;
  WebClientId next_client = 1;
};

}  // namespace swiftlet::ground
