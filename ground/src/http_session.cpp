#include "http_session.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <boost/asio/write.hpp>
#include <boost/beast/websocket.hpp>

#include "swiftlet/ground/access_token.h"
#include "swiftlet/ground/host_policy.h"
#include "swiftlet/ground/static_files.h"
#include "web_socket_session.h"

namespace swiftlet::ground {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

namespace {
std::string_view view(boost::beast::string_view s) { return {s.data(), s.size()}; }
constexpr std::size_t kMaxHeaderBytes = 8 * 1024;  // GET requests only: no bodies
constexpr std::size_t kMaxFileBytes = 8 * 1024 * 1024;
constexpr const char* kBoundary = "swiftletframe";
std::chrono::milliseconds ms(std::uint64_t n) { return std::chrono::milliseconds(n); }
}  // namespace

void HttpSession::count_failure(const beast::error_code& ec) {
  if (ec == beast::error::timeout)
    ++server().stats.timed_out;
  else if (ec != http::error::end_of_stream && ec != asio::error::eof)
    ++server().stats.refused;
}

void HttpSession::close() {
  if (closed_) return;
  closed_ = true;
  beast::error_code ignored;
  stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
  stream_.socket().close(ignored);
  server().mjpeg.erase(
      shared_from_this());  // after an upgrade the slot has moved on; closed_ is set
  server().stats.mjpeg_clients = server().mjpeg.size();
}

void HttpSession::offer(const std::shared_ptr<const MjpegFrame>& frame) {
  if (writing_) {
    if (std::chrono::steady_clock::now() - write_start_ > ms(server().settings.write_timeout_ms)) {
      ++server().stats.timed_out;  // a viewer that stopped reading
      close();
      return;
    }
    ++server().stats.frames_skipped;
    return;
  }
  writing_ = true;
  write_start_ = std::chrono::steady_clock::now();
  frame_ = frame;
  part_header_ =
      std::string("--") + kBoundary +
      "\r\nContent-Type: image/jpeg\r\nContent-Length: " + std::to_string(frame->jpeg.size()) +
      "\r\nX-Frame-Id: " + std::to_string(frame->frame_id) + "\r\n";
  if (frame->capture_us != 0)
    part_header_ += "X-Capture-Us: " + std::to_string(frame->capture_us) + "\r\n";
  part_header_ += "\r\n";
  const std::array<asio::const_buffer, 3> buffers{
      asio::buffer(part_header_), asio::buffer(frame_->jpeg), asio::buffer("\r\n", 2)};
  asio::async_write(stream_.socket(), buffers,
                    [self = shared_from_this()](beast::error_code ec, std::size_t) {
                      self->writing_ = false;
                      if (ec)
                        self->close();
                      else
                        ++self->server().stats.frames_sent;
                    });
}

void HttpSession::read() {
  parser_.emplace();
  parser_->header_limit(kMaxHeaderBytes);
  parser_->body_limit(0);
  // The whole request within the header timeout; on a kept-alive connection, the next one within
  // the idle timeout. A slow or silent client is closed either way.
  const HttpServerSettings& s = server().settings;
  stream_.expires_after(ms(answered_ ? s.idle_timeout_ms : s.header_timeout_ms));
  http::async_read(stream_, buffer_, *parser_,
                   [self = shared_from_this()](beast::error_code ec, std::size_t) {
                     if (ec) {
                       self->count_failure(ec);
                       self->close();
                       return;
                     }
                     // Whatever one request's handling throws (a file that vanished, memory) ends
                     // this connection only, never the ground station.
                     try {
                       self->handle(self->parser_->release());
                     } catch (const std::exception&) {
                       ++self->server().stats.handler_errors;
                       self->close();
                     }
                   });
}

template <class Body>
void HttpSession::send(http::response<Body> response, bool keep_alive,
                       const std::string& set_cookie) {
  response.set(http::field::server, "swiftlet-gcs");
  if (!set_cookie.empty()) response.set(http::field::set_cookie, set_cookie);
  response.keep_alive(keep_alive);
  response.prepare_payload();
  auto holder = std::make_shared<http::response<Body>>(std::move(response));
  stream_.expires_after(ms(server().settings.write_timeout_ms));
  http::async_write(
      stream_, *holder,
      [self = shared_from_this(), holder, keep_alive](beast::error_code ec, std::size_t) {
        if (ec || !keep_alive) {
          if (ec) self->count_failure(ec);
          self->close();
          return;
        }
        self->answered_ = true;
        self->read();
      });
}

void HttpSession::error(http::status status, const std::string& why, unsigned version) {
  if (status == http::status::unauthorized)
    ++server().stats.unauthorized;
  else if (status == http::status::misdirected_request)
    ++server().stats.bad_host;
  else if (status == http::status::forbidden)
    ++server().stats.forbidden_origin;
  else
    ++server().stats.refused;
  http::response<http::string_body> r{status, version};
  r.set(http::field::content_type, "text/plain; charset=utf-8");
  r.body() = why + "\n";
  send(std::move(r), false);
}

bool HttpSession::authorize(const Request& req, std::string& set_cookie) {
  const std::string& token = server().settings.token;
  if (token.empty()) return true;
  if (token_matches(cookie_value(view(req[http::field::cookie]), kTokenCookie), token)) return true;
  if (token_matches(query_value(view(req.target()), "token"), token)) {
    set_cookie = std::string(kTokenCookie) + "=" + token + "; Path=/; HttpOnly; SameSite=Strict";
    return true;
  }
  error(http::status::unauthorized,
        "this ground station needs its token: open the URL `swiftlet gcs` printed", req.version());
  return false;
}

void HttpSession::handle(Request req) {
  ++server().stats.requests;
  // DNS rebinding (host_policy.h): only a Host that names this server is answered at all.
  if (!host_allowed(view(req[http::field::host]), server().settings.hosts)) {
    error(http::status::misdirected_request, "unknown Host: open the ground station by its address",
          req.version());
    return;
  }
  if (req.method() != http::verb::get) {
    error(http::status::method_not_allowed, "only GET", req.version());
    return;
  }
  std::string set_cookie;
  if (!authorize(req, set_cookie)) return;
  const std::string_view target = view(req.target());
  const std::string_view path = target.substr(0, target.find('?'));
  if (path == "/ws") {
    upgrade(std::move(req));
    return;
  }
  if (path == "/video.mjpeg") {
    start_mjpeg();
    return;
  }
  if (path == "/api/telemetry") {
    http::response<http::string_body> r{http::status::ok, req.version()};
    r.set(http::field::content_type, "application/json");
    r.set(http::field::cache_control, "no-store");
    r.body() = *server().telemetry;
    send(std::move(r), req.keep_alive(), set_cookie);
    return;
  }
  serve_file(req, set_cookie);
}

void HttpSession::serve_file(const Request& req, const std::string& set_cookie) {
  const Resolution res = resolve_static_target(std::string(req.target()));
  if (!res.file) {
    error(http::status::bad_request, to_string(res.error), req.version());
    return;
  }
  const std::filesystem::path path =
      std::filesystem::path(server().settings.web_root) / res.file->relative_path;
  std::error_code fe;
  if (!std::filesystem::is_regular_file(path, fe) ||
      std::filesystem::file_size(path, fe) > kMaxFileBytes) {
    error(http::status::not_found, "not found", req.version());
    return;
  }
  std::ifstream in(path, std::ios::binary);
  http::response<http::string_body> r{http::status::ok, req.version()};
  r.set(http::field::content_type, res.file->content_type);
  r.set(http::field::cache_control, "no-cache");
  r.body().assign(std::istreambuf_iterator<char>(in), {});
  send(std::move(r), req.keep_alive(), set_cookie);
}

void HttpSession::upgrade(Request req) {
  if (!beast::websocket::is_upgrade(req)) {
    error(http::status::bad_request, "/ws is a WebSocket", req.version());
    return;
  }
  // Cross-site WebSocket hijacking: browsers send Origin; only our own page may connect (its
  // Host has passed host_allowed). Clients without one (scripts, tests) are not browsers and
  // are held off by the token.
  if (!origin_allowed(view(req[http::field::origin]), view(req[http::field::host]))) {
    error(http::status::forbidden, "WebSocket from another origin refused", req.version());
    return;
  }
  closed_ = true;  // the stream and its connection slot move to the WebSocket session
  std::make_shared<WebSocketSession>(std::move(stream_), std::move(slot_))->accept(std::move(req));
}

void HttpSession::start_mjpeg() {
  mjpeg_header_ = std::string(
                      "HTTP/1.1 200 OK\r\nServer: swiftlet-gcs\r\nContent-Type: "
                      "multipart/x-mixed-replace; boundary=") +
                  kBoundary + "\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n";
  stream_.expires_never();  // frames go out on the socket itself; offer() times out a stuck one
  writing_ = true;
  write_start_ = std::chrono::steady_clock::now();
  asio::async_write(stream_.socket(), asio::buffer(mjpeg_header_),
                    [self = shared_from_this()](beast::error_code ec, std::size_t) {
                      self->writing_ = false;
                      if (ec) {
                        self->close();
                        return;
                      }
                      self->server().mjpeg.insert(self);
                      self->server().stats.mjpeg_clients = self->server().mjpeg.size();
                      self->watch_close();
                    });
}

void HttpSession::watch_close() {
  stream_.socket().async_read_some(asio::buffer(sink_),
                                   [self = shared_from_this()](beast::error_code ec, std::size_t) {
                                     if (ec)
                                       self->close();
                                     else
                                       self->watch_close();
                                   });
}

}  // namespace swiftlet::ground
