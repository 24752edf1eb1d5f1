#include "web_socket_session.h"

#include <boost/asio/buffer.hpp>

namespace swiftlet::ground {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;

WebSocketSession::WebSocketSession(beast::tcp_stream stream, ConnectionSlot slot)
    : ws_(std::move(stream)), slot_(std::move(slot)) {}

void WebSocketSession::accept(http::request<http::empty_body> request) {
  beast::get_lowest_layer(ws_).expires_never();  // the WebSocket's own timeouts take over
  auto timeouts = websocket::stream_base::timeout::suggested(beast::role_type::server);
  timeouts.idle_timeout = std::chrono::seconds(10);  // pings after 5 s of silence; a gone peer
  timeouts.keep_alive_pings = true;                  // is dropped after 10
  ws_.set_option(timeouts);
  ws_.set_option(websocket::stream_base::decorator(
      [](websocket::response_type& r) { r.set(http::field::server, "swiftlet-gcs"); }));
  ws_.read_message_max(server().settings.ws_max_message);
  auto held = std::make_shared<http::request<http::empty_body>>(std::move(request));
  ws_.async_accept(*held, [self = shared_from_this(), held](beast::error_code ec) {
    if (ec) {
      ++self->server().stats.refused;
      self->close();
      return;
    }
    HttpServer::State& s = self->server();
    self->id_ = s.next_client++;
    self->open_ = true;
    self->tokens_ = s.settings.ws_burst;
    self->last_refill_ = Clock::now();
    s.sockets[self->id_] = self;
    s.stats.ws_clients = s.sockets.size();
    try {
      if (s.handlers.on_open) s.handlers.on_open(self->id_);
    } catch (const std::exception&) {
      ++s.stats.handler_errors;
      self->close();
      return;
    }
    self->offer_telemetry(s.telemetry);
    self->read();
  });
}

void WebSocketSession::read() {
  ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
    if (ec) {
      // Beast has already sent the close frame (1009) for an oversized message.
      if (ec == websocket::error::message_too_big) ++self->server().stats.ws_refused;
      self->close();
      return;
    }
    self->on_message();
    self->in_.consume(self->in_.size());
    if (!self->closed_) self->read();
  });
}

bool WebSocketSession::take_token() {
  const Clock::time_point now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - last_refill_).count();
  last_refill_ = now;
  tokens_ = std::min(server().settings.ws_burst, tokens_ + elapsed * server().settings.ws_rate);
  if (tokens_ < 1.0) return false;
  tokens_ -= 1.0;
  return true;
}

void WebSocketSession::on_message() {
  HttpServer::State& s = server();
  if (!take_token()) {
    ++s.stats.ws_rate_limited;
    return;
  }
  if (!ws_.got_text()) {
    ++s.stats.ws_refused;
    enqueue(std::make_shared<const std::string>(
        R"({"t":"error","why":"binary messages are not understood"})"));
    return;
  }
  ++s.stats.ws_messages;
  const std::string text = beast::buffers_to_string(in_.data());
  if (!s.handlers.on_message) return;
  // One page's message must not end the ground station: whatever its handler throws ends this
  // page's session only, and is counted.
  try {
    s.handlers.on_message(id_, text);
  } catch (const std::exception&) {
    ++s.stats.handler_errors;
    close();
  }
}

bool WebSocketSession::stalled() const {
  return writing_ &&
         Clock::now() - write_start_ > std::chrono::milliseconds(server().settings.ws_stall_ms);
}

void WebSocketSession::offer_telemetry(const std::shared_ptr<const std::string>& json) {
  if (closed_) return;
  if (stalled()) {
    ++server().stats.ws_closed_slow;
    close();
    return;
  }
  if (!json) return;
  if (telemetry_.size() >= server().settings.ws_telemetry_backlog) {
    telemetry_.pop_front();
    ++server().stats.ws_telemetry_skipped;
  }
  telemetry_.push_back(json);
  write_next();
}

void WebSocketSession::enqueue(std::shared_ptr<const std::string> text) {
  if (closed_) return;
  if (queue_.size() >= server().settings.ws_max_queued || stalled()) {
    ++server().stats.ws_closed_slow;
    close();
    return;
  }
  queue_.push_back(std::move(text));
  write_next();
}

void WebSocketSession::write_next() {
  if (writing_ || closed_ || !open_) return;
  if (!queue_.empty()) {
    writing_ = std::move(queue_.front());
    queue_.pop_front();
  } else if (telemetry_.size() == 1) {
    writing_ = std::move(telemetry_.front());
    telemetry_.clear();
    ++server().stats.ws_telemetry_sent;
  } else if (!telemetry_.empty()) {
    std::string batch = "[";
    for (const auto& t : telemetry_) {
      if (batch.size() > 1) batch += ',';
      batch += *t;
    }
    batch += ']';
    server().stats.ws_telemetry_sent += telemetry_.size();
    ++server().stats.ws_telemetry_batches;
    telemetry_.clear();
    writing_ = std::make_shared<const std::string>(std::move(batch));
  } else {
    return;
  }
  write_start_ = Clock::now();
  ws_.text(true);
  ws_.async_write(asio::buffer(*writing_),
                  [self = shared_from_this()](beast::error_code ec, std::size_t) {
                    self->writing_.reset();
                    if (ec) {
                      self->close();
                      return;
                    }
                    self->write_next();
                  });
}

void WebSocketSession::close() {
  if (closed_) return;
  closed_ = true;
  beast::error_code ignored;
  auto& socket = beast::get_lowest_layer(ws_).socket();
  socket.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
  socket.close(ignored);
  queue_.clear();
  telemetry_.clear();
  if (!open_) return;
  HttpServer::State& s = server();
  s.sockets.erase(id_);
  s.stats.ws_clients = s.sockets.size();
  if (s.handlers.on_close) s.handlers.on_close(id_);
}

}  // namespace swiftlet::ground
