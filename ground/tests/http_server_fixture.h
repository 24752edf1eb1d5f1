// The HTTP server test fixture: a server on a free loopback port with its io_context on a thread
// of its own, a small web root, and helpers to make requests and read the stats safely.
#pragma once

#include <filesystem>
#include <fstream>
#include <future>
#include <optional>
#include <thread>

#include <boost/asio.hpp>
#include <gtest/gtest.h>

#include "swiftlet/ground/http_server.h"

namespace swiftlet::ground {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

class HttpServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::path(::testing::TempDir()) /
            ("swiftlet-web-" + std::to_string(::getpid()));
    std::filesystem::create_directories(root_ / "js");
    std::ofstream(root_ / "index.html") << "<h1>swiftlet</h1>";
    std::ofstream(root_ / "js" / "app.js") << "console.log(1)";
    std::filesystem::create_directories(root_.parent_path() / "outside");
    std::ofstream(root_.parent_path() / "outside" / "secret.txt") << "secret";
    HttpServerSettings s;
    s.port = 0;
    s.web_root = root_.string();
    configure(s);
    server_ = std::make_unique<HttpServer>(io_, s);
    thread_ = std::thread([this] { io_.run(); });
  }
  virtual void configure(HttpServerSettings&) {}
  void TearDown() override {
    asio::post(io_, [this] { server_.reset(); });
    work_.reset();
    io_.stop();
    thread_.join();
  }
  // One request, the whole response (the server closes or we read until the body is in).
  std::string request(const std::string& raw) {
    asio::io_context client;
    tcp::socket s(client);
    s.connect({asio::ip::make_address("127.0.0.1"), server_->port()});
    asio::write(s, asio::buffer(raw));
    std::string out;
    boost::system::error_code ec;
    char buf[4096];
    for (;;) {
      const std::size_t n = s.read_some(asio::buffer(buf), ec);
      out.append(buf, n);
      if (ec) break;
      const auto end = out.find("\r\n\r\n");
      const auto cl = out.find("Content-Length: ");
      if (end != std::string::npos && cl != std::string::npos &&
          out.size() >= end + 4 + std::stoul(out.substr(cl + 16))) {
        break;
      }
    }
    return out;
  }
  std::string get(const std::string& target) {
    return request("GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
  }
  void publish(std::size_t bytes, std::uint8_t fill) {
    auto frame = std::make_shared<MjpegFrame>();
    frame->jpeg.assign(bytes, fill);
    frame->frame_id = ++published_;
    frame->capture_us = 1000u * published_;
    std::promise<void> done;
    asio::post(io_, [&] {
      server_->publish_frame(frame);
      done.set_value();
    });
    done.get_future().wait();
  }
  HttpServerStats stats() {
    std::promise<HttpServerStats> p;
    asio::post(io_, [&] { p.set_value(server_->stats()); });
    return p.get_future().get();
  }

  std::filesystem::path root_;
  asio::io_context io_;
  std::optional<asio::executor_work_guard<asio::io_context::executor_type>> work_{
      asio::make_work_guard(io_)};
  std::unique_ptr<HttpServer> server_;
  std::uint32_t published_ = 0;  // frames published (their ids: 1, 2, ...)
  std::thread thread_;
};

}  // namespace swiftlet::ground
