// The ground station's HTTP server over real loopback sockets: static files and the traversal
// guard, refusals, the MJPEG stream, and a stalled client that must not hold up another. The
// WebSocket and token tests (web_socket_test.cpp) share this fixture.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <thread>

#include <boost/asio.hpp>

#include "http_server_fixture.h"

namespace swiftlet::ground {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

TEST_F(HttpServerTest, ServesTheWebRootAndRefusesTheRest) {
  const std::string index = get("/");
  EXPECT_NE(index.find("200 OK"), std::string::npos);
  EXPECT_NE(index.find("text/html"), std::string::npos);
  EXPECT_NE(index.find("<h1>swiftlet</h1>"), std::string::npos);
  EXPECT_NE(get("/js/app.js").find("text/javascript"), std::string::npos);
  EXPECT_NE(get("/missing.js").find("404"), std::string::npos);
  for (const char* t : {"/../outside/secret.txt", "/%2e%2e/outside/secret.txt", "/js/..%2f..%2foutside/secret.txt"}) {
    const std::string r = get(t);
    EXPECT_NE(r.find("400"), std::string::npos) << t;
    EXPECT_EQ(r.find("secret\n"), std::string::npos) << t;
  }
  EXPECT_NE(request("POST / HTTP/1.1\r\nHost: x\r\nContent-Length: 0\r\n\r\n").find("405"), std::string::npos);
  // A header past the limit is refused without an answer; garbage likewise.
  EXPECT_EQ(request("GET / HTTP/1.1\r\nX: " + std::string(20000, 'a') + "\r\n\r\n").find("200"), std::string::npos);
  EXPECT_EQ(request("\x16\x03\x01 not http\r\n\r\n").find("200"), std::string::npos);
  EXPECT_GE(stats().refused, 6u);
}

TEST_F(HttpServerTest, TelemetryIsTheLatestJson) {
  std::promise<void> done;
  asio::post(io_, [&] {
    server_->publish_telemetry(std::make_shared<const std::string>(R"({"state":"ARMED"})"));
    done.set_value();
  });
  done.get_future().wait();
  const std::string r = get("/api/telemetry");
  EXPECT_NE(r.find("application/json"), std::string::npos);
  EXPECT_NE(r.find(R"({"state":"ARMED"})"), std::string::npos);
}

// Reads one whole MJPEG part (boundary, headers, `size` bytes of JPEG) within the budget.
bool read_part(tcp::socket& s, std::string& pending, std::size_t size, std::chrono::milliseconds budget) {
  char buf[65536];
  const auto end = std::chrono::steady_clock::now() + budget;
  s.non_blocking(true);
  for (;;) {
    const auto at = pending.find("--swiftletframe\r\n");
    if (at != std::string::npos) {
      const auto body = pending.find("\r\n\r\n", at);
      if (body != std::string::npos && pending.size() >= body + 4 + size + 2) {
        pending.erase(0, body + 4 + size + 2);
        return true;
      }
    }
    if (std::chrono::steady_clock::now() >= end) return false;
    boost::system::error_code ec;
    const std::size_t n = s.read_some(asio::buffer(buf), ec);
    if (ec == asio::error::would_block) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      continue;
    }
    if (ec) return false;
    pending.append(buf, n);
  }
}

TEST_F(HttpServerTest, MjpegStreamCarriesEachPublishedFrame) {
  asio::io_context client;
  tcp::socket s(client);
  s.connect({asio::ip::make_address("127.0.0.1"), server_->port()});
  asio::write(s, asio::buffer(std::string("GET /video.mjpeg HTTP/1.1\r\nHost: x\r\n\r\n")));
  std::string head(256, '\0');
  head.resize(s.read_some(asio::buffer(head)));
  EXPECT_NE(head.find("multipart/x-mixed-replace; boundary=swiftletframe"), std::string::npos);
  while (stats().mjpeg_clients == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::size_t got = 0;
  std::string pending = head.substr(head.find("\r\n\r\n") + 4);
  for (int i = 0; i < 5; ++i) {
    publish(1000, static_cast<std::uint8_t>(i));
    got += read_part(s, pending, 1000, std::chrono::milliseconds(2000)) ? 1u : 0u;
    while (stats().frames_sent < got) std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  EXPECT_EQ(got, 5u);
  EXPECT_EQ(stats().frames_sent, 5u);
}

TEST_F(HttpServerTest, AStalledClientSkipsFramesAndDoesNotSlowAnother) {
  asio::io_context client;
  tcp::socket stalled(client), live(client);
  for (tcp::socket* s : {&stalled, &live}) {
    s->connect({asio::ip::make_address("127.0.0.1"), server_->port()});
    asio::write(*s, asio::buffer(std::string("GET /video.mjpeg HTTP/1.1\r\nHost: x\r\n\r\n")));
  }
  while (stats().mjpeg_clients < 2) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  // 40 frames of 400 KB: far more than the stalled client's socket buffers hold. The live
  // client reads each whole frame before the next is published, so it is never busy.
  std::size_t live_parts = 0;
  std::string pending;
  char header[512];
  live.non_blocking(false);
  pending.append(header, live.read_some(asio::buffer(header)));
  for (int i = 0; i < 40; ++i) {
    const std::uint64_t sent = stats().frames_sent;
    publish(400 * 1024, 0x55);
    if (read_part(live, pending, 400 * 1024, std::chrono::milliseconds(3000))) ++live_parts;
    // Let the server see the live write finish before the next frame is offered.
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
    while (stats().frames_sent == sent && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
  }
  EXPECT_EQ(live_parts, 40u);  // the reader gets every frame, whatever the stalled one does
  EXPECT_GT(stats().frames_skipped, 10u);
}

}  // namespace
}  // namespace swiftlet::ground
