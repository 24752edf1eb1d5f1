#include "swiftlet/ground/http_server.h"

#include <boost/asio/write.hpp>

#include "http_session.h"
#include "web_socket_session.h"

namespace swiftlet::ground {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

void HttpServer::State::accept() {
  acceptor.async_accept(
      [self = shared_from_this()](boost::system::error_code ec, tcp::socket socket) {
        if (ec == asio::error::operation_aborted || !self->acceptor.is_open()) return;
        if (ec) {
          // Out of file descriptors (or another failure): the pending connection stays queued, so
          // trying again at once would spin. Wait, then try again.
          ++self->stats.accept_errors;
          self->backoff.expires_after(std::chrono::milliseconds(self->settings.accept_backoff_ms));
          self->backoff.async_wait([self](boost::system::error_code e) {
            if (!e && self->acceptor.is_open()) self->accept();
          });
          return;
        }
        if (self->stats.connections >= self->settings.max_connections) {
          self->refuse_busy(std::move(socket));
        } else {
          std::make_shared<HttpSession>(std::move(socket), ConnectionSlot(self))->start();
        }
        self->accept();
      });
}

void HttpServer::State::refuse_busy(tcp::socket socket) {
  ++stats.refused_busy;
  static const std::string kBusy =
      "HTTP/1.1 503 Service Unavailable\r\nServer: swiftlet-gcs\r\nContent-Type: text/plain; "
      "charset=utf-8\r\n"
      "Content-Length: 21\r\nConnection: close\r\n\r\ntoo many connections\n";
  auto held = std::make_shared<tcp::socket>(std::move(socket));
  asio::async_write(*held, asio::buffer(kBusy), [held](boost::system::error_code, std::size_t) {
    boost::system::error_code ignored;
    held->shutdown(tcp::socket::shutdown_both, ignored);
    held->close(ignored);
  });
}

HttpServer::HttpServer(asio::io_context& io, HttpServerSettings settings)
    : state_(std::make_shared<State>(io, std::move(settings))) {
  const tcp::endpoint at(asio::ip::make_address(state_->settings.address), state_->settings.port);
  state_->acceptor.open(at.protocol());
  state_->acceptor.set_option(asio::socket_base::reuse_address(true));
  state_->acceptor.bind(at);
  state_->acceptor.listen();
  state_->accept();
}

HttpServer::~HttpServer() {
  boost::system::error_code ignored;
  state_->acceptor.close(ignored);
  state_->backoff.cancel();
  state_->handlers = {};  // the caller's handlers may be gone after this
  // Sessions hold the server state and the state holds them: break the cycle.
  const auto mjpeg = std::move(state_->mjpeg);
  state_->mjpeg.clear();
  for (const auto& s : mjpeg) s->close();
  const auto sockets = std::move(state_->sockets);
  state_->sockets.clear();
  for (const auto& [id, s] : sockets) s->close();
}

std::uint16_t HttpServer::port() const { return state_->acceptor.local_endpoint().port(); }

void HttpServer::set_websocket_handlers(WebSocketHandlers handlers) {
  state_->handlers = std::move(handlers);
}

void HttpServer::publish_frame(const std::shared_ptr<const MjpegFrame>& frame) {
  const auto clients = state_->mjpeg;  // a failed write may erase from the set
  for (const auto& c : clients) c->offer(frame);
}

void HttpServer::publish_telemetry(const std::shared_ptr<const std::string>& json) {
  state_->telemetry = json;
  const auto clients = state_->sockets;  // a stalled client is closed and erased on the way
  for (const auto& [id, c] : clients) c->offer_telemetry(json);
}

void HttpServer::send(WebClientId client, std::string text) {
  const auto it = state_->sockets.find(client);
  if (it == state_->sockets.end()) return;
  const auto session = it->second;
  session->enqueue(std::make_shared<const std::string>(std::move(text)));
}

void HttpServer::broadcast(const std::string& text) {
  const auto message = std::make_shared<const std::string>(text);
  const auto clients = state_->sockets;
  for (const auto& [id, c] : clients) c->enqueue(message);
}

HttpServerStats HttpServer::stats() const { return state_->stats; }

}  // namespace swiftlet::ground
