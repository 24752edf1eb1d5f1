// The ground station's WebSocket and access token over real loopback sockets: messages both
// ways, oversized / binary / too many messages, another origin, a stalled client that must not
// hold up another, and the token when serving beyond localhost.
#include <atomic>
#include <chrono>
#include <mutex>

#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "http_server_fixture.h"

namespace swiftlet::ground {
namespace {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
using Client = websocket::stream<tcp::socket>;
using namespace std::chrono_literals;

class WebSocketTest : public HttpServerTest {
 protected:
  void configure(HttpServerSettings& s) override {
    s.ws_max_message = 1024;
    s.ws_rate = 50.0;
    s.ws_burst = 20.0;
    s.ws_stall_ms = 300;
    s.ws_max_queued = 64;
  }
  void SetUp() override {
    HttpServerTest::SetUp();
    on_io([this] {
      WebSocketHandlers h;
      h.on_open = [this](WebClientId id) { opened_ = id; };
      h.on_message = [this](WebClientId id, std::string_view text) {
        std::lock_guard lock(mutex_);
        messages_.emplace_back(id, std::string(text));
      };
      h.on_close = [this](WebClientId) { ++closed_; };
      server_->set_websocket_handlers(h);
    });
  }
  void on_io(std::function<void()> f) {
    std::promise<void> done;
    asio::post(io_, [&] {
      f();
      done.set_value();
    });
    done.get_future().wait();
  }
  // Opens a WebSocket to /ws; `origin` and `cookie` go into the upgrade request when set.
  std::unique_ptr<Client> open(const std::string& origin = {}, const std::string& target = "/ws",
                               beast::error_code* failure = nullptr) {
    auto c = std::make_unique<Client>(client_io_);
    c->next_layer().connect({asio::ip::make_address("127.0.0.1"), server_->port()});
    c->set_option(websocket::stream_base::decorator([origin](websocket::request_type& r) {
      if (!origin.empty()) r.set(beast::http::field::origin, origin);
    }));
    beast::error_code ec;
    c->handshake("127.0.0.1:" + std::to_string(server_->port()), target, ec);
    if (failure != nullptr)
      *failure = ec;
    else
      EXPECT_FALSE(ec) << ec.message();
    return c;
  }
  std::size_t message_count() {
    std::lock_guard lock(mutex_);
    return messages_.size();
  }
  bool wait_for(const std::function<bool()>& done, std::chrono::milliseconds budget = 3000ms) {
    const auto end = std::chrono::steady_clock::now() + budget;
    while (!done()) {
      if (std::chrono::steady_clock::now() > end) return false;
      std::this_thread::sleep_for(1ms);
    }
    return true;
  }
  void publish_telemetry(const std::string& json) {
    on_io([&] { server_->publish_telemetry(std::make_shared<const std::string>(json)); });
  }
  static std::string read_text(Client& c) {
    beast::flat_buffer b;
    c.read(b);
    return beast::buffers_to_string(b.data());
  }

  asio::io_context client_io_;
  std::mutex mutex_;
  std::vector<std::pair<WebClientId, std::string>> messages_;
  std::atomic<WebClientId> opened_{0};
  std::atomic<int> closed_{0};
};

TEST_F(WebSocketTest, TelemetryDownMessagesUpRepliesToOneClient) {
  publish_telemetry(R"({"t":"telemetry","n":1})");
  auto c = open();
  EXPECT_EQ(read_text(*c), R"({"t":"telemetry","n":1})");  // the newest, at once on opening
  ASSERT_TRUE(wait_for([&] { return opened_.load() != 0; }));
  publish_telemetry(R"({"t":"telemetry","n":2})");
  EXPECT_EQ(read_text(*c), R"({"t":"telemetry","n":2})");
  c->text(true);
  c->write(asio::buffer(std::string(R"({"t":"kill"})")));
  ASSERT_TRUE(wait_for([&] { return message_count() == 1; }));
  {
    std::lock_guard lock(mutex_);
    EXPECT_EQ(messages_[0].first, opened_.load());
    EXPECT_EQ(messages_[0].second, R"({"t":"kill"})");
  }
  on_io([&] { server_->send(opened_.load(), R"({"t":"param"})"); });
  EXPECT_EQ(read_text(*c), R"({"t":"param"})");
  c->close(websocket::close_code::normal);
  EXPECT_TRUE(wait_for([&] { return closed_.load() == 1; }));
  EXPECT_EQ(stats().ws_clients, 0u);
}

// Snapshots that arrive while a write is out are not skipped (the page's recorder needs every
// one): they go together in the next message, a JSON array, oldest first; beyond the backlog
// the oldest are skipped and counted.
TEST_F(WebSocketTest, TelemetryDuringAWriteIsBatchedNotSkipped) {
  auto c = open();
  EXPECT_EQ(read_text(*c), "{}");  // nothing published yet
  ASSERT_TRUE(wait_for([&] { return opened_.load() != 0; }));
  auto burst = [&](int from, int to) {  // in one handler: all but the first wait for its write
    on_io([&] {
      for (int n = from; n <= to; ++n) {
        server_->publish_telemetry(std::make_shared<const std::string>(R"({"t":"telemetry","n":)" +
                                                                       std::to_string(n) + "}"));
      }
    });
  };
  auto receive = [&](std::size_t count) {
    std::vector<int> got;
    int messages = 0;
    while (got.size() < count) {
      const auto j = nlohmann::json::parse(read_text(*c));
      ++messages;
      for (const auto& one : j.is_array() ? j : nlohmann::json::array({j}))
        got.push_back(one["n"].get<int>());
    }
    return std::make_pair(got, messages);
  };
  burst(1, 30);
  const auto [all, messages] = receive(30);
  for (int n = 1; n <= 30; ++n) EXPECT_EQ(all[static_cast<std::size_t>(n - 1)], n);
  EXPECT_LT(messages, 30);  // batched
  EXPECT_EQ(stats().ws_telemetry_skipped, 0u);
  EXPECT_GE(stats().ws_telemetry_batches, 1u);
  // 120 at once: the newest 50 wait (and the first alone, if the last write had finished).
  burst(101, 220);
  std::vector<int> kept;
  while (kept.empty() || kept.back() != 220) {
    const auto [some, m] = receive(1);
    kept.insert(kept.end(), some.begin(), some.end());
  }
  ASSERT_GE(kept.size(), 50u);
  for (std::size_t i = 0; i < 50; ++i)
    EXPECT_EQ(kept[kept.size() - 50 + i], 171 + static_cast<int>(i));
  EXPECT_EQ(stats().ws_telemetry_skipped + kept.size(), 120u);
}

TEST_F(WebSocketTest, OversizedMessageClosesWith1009) {
  auto c = open();
  read_text(*c);  // the first telemetry
  c->text(true);
  beast::error_code ec;
  // Just over the 1 KB limit, so the frame leaves in one write and the server refuses it
  // from its header before the client has finished sending.
  c->write(asio::buffer(std::string(1100, 'x')), ec);
  ASSERT_FALSE(ec) << ec.message();
  beast::flat_buffer b;
  c->read(b, ec);
  EXPECT_TRUE(ec);  // closed (or reset: Beast's server teardown may close before the peer's FIN)
  EXPECT_EQ(c->reason().code, websocket::close_code::too_big);
  EXPECT_TRUE(wait_for([&] { return closed_.load() == 1; }));
  EXPECT_EQ(message_count(), 0u);  // nothing of it reached the ground station
  EXPECT_EQ(stats().ws_refused, 1u);
}

TEST_F(WebSocketTest, BinaryMessagesAreAnsweredWithAnError) {
  auto c = open();
  read_text(*c);
  c->binary(true);
  c->write(asio::buffer(std::string("\x01\x02\x03", 3)));
  EXPECT_NE(read_text(*c).find("binary messages are not understood"), std::string::npos);
  EXPECT_EQ(message_count(), 0u);
  EXPECT_EQ(stats().ws_refused, 1u);
}

TEST_F(WebSocketTest, MessagesBeyondTheRateAreDropped) {
  auto c = open();
  read_text(*c);
  c->text(true);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 200; ++i) c->write(asio::buffer(std::string(R"({"t":"param_list"})")));
  ASSERT_TRUE(wait_for([&] { return message_count() + stats().ws_rate_limited == 200; }));
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // At most the burst of 20 plus 50 per second for as long as the server was taking them.
  EXPECT_LE(message_count(), static_cast<std::size_t>(20 + 50 * elapsed) + 1);
  EXPECT_GE(message_count(), 20u);
  EXPECT_GT(stats().ws_rate_limited, 100u);
}

TEST_F(WebSocketTest, AnotherOriginIsRefused) {
  beast::error_code ec;
  auto evil = open("http://evil.example", "/ws", &ec);
  EXPECT_TRUE(ec);
  EXPECT_EQ(stats().forbidden_origin, 1u);
  auto own = open("http://127.0.0.1:" + std::to_string(server_->port()));  // our own page
  EXPECT_FALSE(read_text(*own).empty());
}

TEST_F(WebSocketTest, AStalledClientIsClosedAndDoesNotSlowAnother) {
  auto stalled = open();  // never reads from here on
  auto live = open();
  ASSERT_TRUE(wait_for([&] { return stats().ws_clients == 2; }));
  read_text(*live);  // the telemetry every client gets on opening
  // 64 KB snapshots: the stalled client's socket buffers fill after a few dozen.
  std::size_t live_got = 0;
  for (int i = 0; i < 150; ++i) {
    publish_telemetry(std::string(64 * 1024, static_cast<char>('a' + i % 26)));
    const std::string m = read_text(*live);
    if (m.size() == 64 * 1024) ++live_got;
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_GE(live_got, 150u);
  ASSERT_TRUE(wait_for([&] { return stats().ws_clients == 1; }));
  EXPECT_GE(stats().ws_closed_slow, 1u);
  EXPECT_GE(closed_.load(), 1);
}

class TokenTest : public WebSocketTest {
 protected:
  void configure(HttpServerSettings& s) override { s.token = "0123456789abcdef0123456789abcdef"; }
};

TEST_F(TokenTest, EveryRequestNeedsTheToken) {
  EXPECT_NE(get("/").find("401"), std::string::npos);
  EXPECT_NE(get("/?token=wrong").find("401"), std::string::npos);
  EXPECT_NE(get("/api/telemetry").find("401"), std::string::npos);
  const std::string first = get("/?token=0123456789abcdef0123456789abcdef");
  EXPECT_NE(first.find("200 OK"), std::string::npos);
  EXPECT_NE(first.find("Set-Cookie: swiftlet_token=0123456789abcdef0123456789abcdef; Path=/; "
                       "HttpOnly; SameSite=Strict"),
            std::string::npos);
  const std::string later = request(
      "GET /js/app.js HTTP/1.1\r\nHost: 127.0.0.1\r\nCookie: "
      "swiftlet_token=0123456789abcdef0123456789abcdef\r\n"
      "Connection: close\r\n\r\n");
  EXPECT_NE(later.find("200 OK"), std::string::npos);
  beast::error_code ec;
  open({}, "/ws", &ec);
  EXPECT_TRUE(ec);  // 401 on the upgrade
  auto ok = open({}, "/ws?token=0123456789abcdef0123456789abcdef");
  EXPECT_FALSE(read_text(*ok).empty());
  EXPECT_GE(stats().unauthorized, 4u);
}

}  // namespace
}  // namespace swiftlet::ground
