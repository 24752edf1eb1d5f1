// The ground station's HTTP server over real loopback sockets: static files and the traversal
// guard, refusals, the MJPEG stream, and a stalled client that must not hold up another. The
// WebSocket and token tests (web_socket_test.cpp) share this fixture.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <thread>
#include <utility>  // before boost/asio.hpp: Boost 1.74's awaitable.hpp uses std::exchange without it

#include <boost/asio.hpp>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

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
  for (const char* t : {"/../outside/secret.txt", "/%2e%2e/outside/secret.txt",
                        "/js/..%2f..%2foutside/secret.txt"}) {
    const std::string r = get(t);
    EXPECT_NE(r.find("400"), std::string::npos) << t;
    EXPECT_EQ(r.find("secret\n"), std::string::npos) << t;
  }
  EXPECT_NE(request("POST / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 0\r\n\r\n").find("405"),
            std::string::npos);
  // A header past the limit is refused without an answer; garbage likewise.
  EXPECT_EQ(request("GET / HTTP/1.1\r\nX: " + std::string(20000, 'a') + "\r\n\r\n").find("200"),
            std::string::npos);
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
// Reads one MJPEG part of `size` bytes; its headers (when wanted) into *headers.
bool read_part(tcp::socket& s, std::string& pending, std::size_t size,
               std::chrono::milliseconds budget, std::string* headers = nullptr) {
  char buf[65536];
  const auto end = std::chrono::steady_clock::now() + budget;
  s.non_blocking(true);
  for (;;) {
    const auto at = pending.find("--swiftletframe\r\n");
    if (at != std::string::npos) {
      const auto body = pending.find("\r\n\r\n", at);
      if (body != std::string::npos && pending.size() >= body + 4 + size + 2) {
        if (headers != nullptr) *headers = pending.substr(at, body - at);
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
  asio::write(s, asio::buffer(std::string("GET /video.mjpeg HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")));
  std::string head(256, '\0');
  head.resize(s.read_some(asio::buffer(head)));
  EXPECT_NE(head.find("multipart/x-mixed-replace; boundary=swiftletframe"), std::string::npos);
  while (stats().mjpeg_clients == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::size_t got = 0;
  std::string pending = head.substr(head.find("\r\n\r\n") + 4);
  for (int i = 0; i < 5; ++i) {
    publish(1000, static_cast<std::uint8_t>(i));
    std::string headers;
    got += read_part(s, pending, 1000, std::chrono::milliseconds(2000), &headers) ? 1u : 0u;
    // The frame's id and capture time, for the page's own frame rate and latency.
    EXPECT_NE(headers.find("\r\nX-Frame-Id: " + std::to_string(i + 1) + "\r\n"), std::string::npos)
        << headers;
    EXPECT_NE(headers.find("\r\nX-Capture-Us: " + std::to_string(1000 * (i + 1))),
              std::string::npos)
        << headers;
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
    asio::write(*s,
                asio::buffer(std::string("GET /video.mjpeg HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")));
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

// DNS rebinding: a page from a name the attacker re-points at 127.0.0.1 sends that name as
// Host, and as Origin on the WebSocket. Neither a file, the telemetry nor the socket is served.
TEST_F(HttpServerTest, AHostThatDoesNotNameThisServerIsRefused) {
  const auto with_host = [&](const std::string& target, const std::string& host,
                             const std::string& extra = {}) {
    return request("GET " + target + " HTTP/1.1\r\nHost: " + host + "\r\n" + extra +
                   "Connection: close\r\n\r\n");
  };
  EXPECT_NE(
      with_host("/api/telemetry", "evil.example:" + std::to_string(server_->port())).find("421"),
      std::string::npos);
  EXPECT_NE(with_host("/", "evil.example").find("421"), std::string::npos);
  EXPECT_NE(with_host("/", "").find("421"), std::string::npos);
  const std::string upgrade =
      "Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Version: 13\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nOrigin: http://evil.example\r\n";
  const std::string ws = request("GET /ws HTTP/1.1\r\nHost: evil.example\r\n" + upgrade + "\r\n");
  EXPECT_NE(ws.find("421"), std::string::npos);
  EXPECT_EQ(ws.find("101"), std::string::npos);
  EXPECT_EQ(stats().bad_host, 4u);
  EXPECT_NE(with_host("/", "localhost:" + std::to_string(server_->port())).find("200 OK"),
            std::string::npos);
}

class HttpLimitsTest : public HttpServerTest {
 protected:
  void configure(HttpServerSettings& s) override {
    s.header_timeout_ms = 300;
    s.idle_timeout_ms = 500;
    s.max_connections = 4;
    s.accept_backoff_ms = 100;
  }
  tcp::socket connect() {
    tcp::socket s(client_);
    s.connect({asio::ip::make_address("127.0.0.1"), server_->port()});
    return s;
  }
  // Milliseconds until the server closes `s` (reads and discards what it sends), or -1 after
  // `budget_ms`.
  static long closed_after_ms(tcp::socket& s, long budget_ms) {
    const auto start = std::chrono::steady_clock::now();
    s.non_blocking(true);
    char buf[4096];
    for (;;) {
      boost::system::error_code ec;
      s.read_some(asio::buffer(buf), ec);
      const long elapsed = static_cast<long>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                                 std::chrono::steady_clock::now() - start)
                                                 .count());
      if (ec && ec != asio::error::would_block) return elapsed;
      if (elapsed > budget_ms) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  bool wait_until(const std::function<bool()>& done, int budget_ms = 3000) {
    for (int i = 0; i < budget_ms && !done(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return done();
  }
  asio::io_context client_;
};

TEST_F(HttpLimitsTest, ARequestThatDoesNotArriveWholeInTimeIsClosed) {
  tcp::socket slow = connect();
  asio::write(slow,
              asio::buffer(std::string("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n")));  // never ends
  const long ms = closed_after_ms(slow, 3000);
  EXPECT_GE(ms, 250);
  EXPECT_LE(ms, 2000);
  EXPECT_EQ(stats().timed_out, 1u);
}

TEST_F(HttpLimitsTest, AKeptAliveConnectionIsClosedWhenIdle) {
  tcp::socket s = connect();
  asio::write(s, asio::buffer(std::string("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")));
  const long ms = closed_after_ms(s, 4000);  // the response, then silence until the idle limit
  EXPECT_GE(ms, 450);
  EXPECT_LE(ms, 2500);
  EXPECT_EQ(stats().requests, 1u);
  EXPECT_EQ(stats().timed_out, 1u);
}

TEST_F(HttpLimitsTest, ConnectionsBeyondTheCapGet503AndTheCapFreesUp) {
  std::vector<tcp::socket> held;
  for (int i = 0; i < 4; ++i) held.push_back(connect());
  ASSERT_TRUE(wait_until([&] { return stats().connections == 4; }));
  tcp::socket extra = connect();
  std::string reply(256, '\0');
  reply.resize(extra.read_some(asio::buffer(reply)));
  EXPECT_NE(reply.find("503"), std::string::npos);
  EXPECT_EQ(stats().refused_busy, 1u);
  held.pop_back();  // one closes: there is room again
  ASSERT_TRUE(wait_until([&] { return stats().connections == 3; }));
  EXPECT_NE(get("/").find("200 OK"), std::string::npos);
}

// Out of file descriptors, accept fails while the connection stays queued: the server must wait
// before trying again (it once spun on it), and serve the queue when descriptors are back.
TEST_F(HttpLimitsTest, AcceptFailuresBackOffAndRecover) {
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_NOFILE, &saved), 0);
  tcp::socket waiting(client_);
  waiting.open(tcp::v4());
  // No free descriptor at all: the limit just above the highest open one, the holes below filled.
  int highest = 0;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) {
    highest = std::max(highest, std::stoi(e.path().filename().string()));
  }
  rlimit tight = saved;
  tight.rlim_cur = static_cast<rlim_t>(highest) + 1;
  ASSERT_EQ(setrlimit(RLIMIT_NOFILE, &tight), 0);
  std::vector<int> fillers;
  for (int fd; (fd = ::dup(waiting.native_handle())) >= 0;) fillers.push_back(fd);
  waiting.connect({asio::ip::make_address("127.0.0.1"), server_->port()});  // queued by the kernel
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const std::uint64_t errors = stats().accept_errors;
  for (const int fd : fillers) ::close(fd);
  ASSERT_EQ(setrlimit(RLIMIT_NOFILE, &saved), 0);
  EXPECT_GE(errors, 1u);
  EXPECT_LE(errors, 10u);  // about one per 100 ms, not thousands
  asio::write(
      waiting,
      asio::buffer(std::string("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n")));
  std::string reply(512, '\0');
  boost::system::error_code ec;
  reply.resize(asio::read(waiting, asio::buffer(reply), asio::transfer_at_least(12), ec));
  EXPECT_NE(reply.find("200 OK"), std::string::npos);
}

}  // namespace
}  // namespace swiftlet::ground
