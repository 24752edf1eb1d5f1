#include "swiftlet/ground/http_server.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "swiftlet/ground/static_files.h"

namespace swiftlet::ground {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

namespace {
constexpr std::size_t kMaxHeaderBytes = 8 * 1024;  // GET requests only: no bodies
constexpr std::size_t kMaxFileBytes = 8 * 1024 * 1024;
constexpr const char* kBoundary = "swiftletframe";
}  // namespace

class Session;

struct HttpServer::Impl : std::enable_shared_from_this<HttpServer::Impl> {
  Impl(asio::io_context& context, HttpServerSettings s) : settings(std::move(s)), acceptor(context) {}
  void accept();

  HttpServerSettings settings;
  tcp::acceptor acceptor;
  HttpServerStats stats;
  std::string telemetry = "{}";
  std::set<std::shared_ptr<Session>> mjpeg;
};

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, std::shared_ptr<HttpServer::Impl> server)
      : stream_(std::move(socket)), server_(std::move(server)) {}

  void start() { read(); }

  void close() {
    if (closed_) return;
    closed_ = true;
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
    stream_.socket().close(ignored);
    server_->mjpeg.erase(shared_from_this());
    server_->stats.mjpeg_clients = server_->mjpeg.size();
  }

  // MJPEG: one part per frame, only when the last one has gone out.
  void offer(const std::shared_ptr<const std::vector<std::uint8_t>>& jpeg) {
    if (writing_) {
      ++server_->stats.frames_skipped;
      return;
    }
    writing_ = true;
    frame_ = jpeg;
    part_header_ = std::string("--") + kBoundary + "\r\nContent-Type: image/jpeg\r\nContent-Length: " +
                   std::to_string(jpeg->size()) + "\r\n\r\n";
    const std::array<asio::const_buffer, 3> buffers{asio::buffer(part_header_), asio::buffer(*frame_),
                                                   asio::buffer("\r\n", 2)};
    asio::async_write(stream_.socket(), buffers, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      self->writing_ = false;
      if (ec) self->close();
      else ++self->server_->stats.frames_sent;
    });
  }

 private:
  void read() {
    parser_.emplace();
    parser_->header_limit(kMaxHeaderBytes);
    parser_->body_limit(0);
    http::async_read(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) {
        if (ec != http::error::end_of_stream && ec != asio::error::eof) ++self->server_->stats.refused;
        self->close();
        return;
      }
      self->handle(self->parser_->release());
    });
  }

  template <class Body>
  void send(http::response<Body> response, bool keep_alive) {
    response.set(http::field::server, "swiftlet-gcs");
    response.keep_alive(keep_alive);
    response.prepare_payload();
    auto holder = std::make_shared<http::response<Body>>(std::move(response));
    http::async_write(stream_, *holder, [self = shared_from_this(), holder, keep_alive](beast::error_code ec, std::size_t) {
      if (ec || !keep_alive) {
        self->close();
        return;
      }
      self->read();
    });
  }

  void error(http::status status, const std::string& why, unsigned version) {
    ++server_->stats.refused;
    http::response<http::string_body> r{status, version};
    r.set(http::field::content_type, "text/plain; charset=utf-8");
    r.body() = why + "\n";
    send(std::move(r), false);
  }

  void handle(const http::request<http::empty_body>& req) {
    ++server_->stats.requests;
    if (req.method() != http::verb::get) {
      error(http::status::method_not_allowed, "only GET", req.version());
      return;
    }
    const std::string target(req.target());
    if (target == "/video.mjpeg") {
      start_mjpeg();
      return;
    }
    if (target == "/api/telemetry") {
      http::response<http::string_body> r{http::status::ok, req.version()};
      r.set(http::field::content_type, "application/json");
      r.set(http::field::cache_control, "no-store");
      r.body() = server_->telemetry;
      send(std::move(r), req.keep_alive());
      return;
    }
    const Resolution res = resolve_static_target(target);
    if (!res.file) {
      error(http::status::bad_request, to_string(res.error), req.version());
      return;
    }
    const std::filesystem::path path = std::filesystem::path(server_->settings.web_root) / res.file->relative_path;
    std::error_code fe;
    if (!std::filesystem::is_regular_file(path, fe) || std::filesystem::file_size(path, fe) > kMaxFileBytes) {
      error(http::status::not_found, "not found", req.version());
      return;
    }
    std::ifstream in(path, std::ios::binary);
    http::response<http::string_body> r{http::status::ok, req.version()};
    r.set(http::field::content_type, res.file->content_type);
    r.set(http::field::cache_control, "no-cache");
    r.body().assign(std::istreambuf_iterator<char>(in), {});
    send(std::move(r), req.keep_alive());
  }

  void start_mjpeg() {
    mjpeg_header_ = std::string("HTTP/1.1 200 OK\r\nServer: swiftlet-gcs\r\nContent-Type: multipart/x-mixed-replace; boundary=") +
                    kBoundary + "\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n";
    writing_ = true;
    asio::async_write(stream_.socket(), asio::buffer(mjpeg_header_), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      self->writing_ = false;
      if (ec) {
        self->close();
        return;
      }
      self->server_->mjpeg.insert(self);
      self->server_->stats.mjpeg_clients = self->server_->mjpeg.size();
      self->watch_close();
    });
  }
  // An MJPEG client never sends again; a read completing (with EOF) means it has gone.
  void watch_close() {
    stream_.socket().async_read_some(asio::buffer(sink_), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) self->close();
      else self->watch_close();
    });
  }


  beast::tcp_stream stream_;
  std::shared_ptr<HttpServer::Impl> server_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::empty_body>> parser_;
  std::string mjpeg_header_, part_header_;
  std::shared_ptr<const std::vector<std::uint8_t>> frame_;
  std::array<char, 64> sink_{};
  bool writing_ = false;
  bool closed_ = false;
};

void HttpServer::Impl::accept() {
  acceptor.async_accept([self = shared_from_this()](beast::error_code ec, tcp::socket socket) {
    if (ec == asio::error::operation_aborted) return;
    if (!ec) std::make_shared<Session>(std::move(socket), self)->start();
    self->accept();
  });
}

HttpServer::HttpServer(asio::io_context& io, HttpServerSettings settings)
    : impl_(std::make_shared<Impl>(io, std::move(settings))) {
  const tcp::endpoint at(asio::ip::make_address(impl_->settings.address), impl_->settings.port);
  impl_->acceptor.open(at.protocol());
  impl_->acceptor.set_option(asio::socket_base::reuse_address(true));
  impl_->acceptor.bind(at);
  impl_->acceptor.listen();
  impl_->accept();
}

HttpServer::~HttpServer() {
  beast::error_code ignored;
  impl_->acceptor.close(ignored);
  // Sessions hold the server state and the MJPEG set holds them: break the cycle.
  const auto sessions = std::move(impl_->mjpeg);
  impl_->mjpeg.clear();
  for (const auto& s : sessions) s->close();
}

std::uint16_t HttpServer::port() const { return impl_->acceptor.local_endpoint().port(); }

void HttpServer::publish_frame(std::shared_ptr<const std::vector<std::uint8_t>> jpeg) {
  const auto clients = impl_->mjpeg;  // a failed write may erase from the set
  for (const auto& c : clients) c->offer(jpeg);
}

void HttpServer::set_telemetry(std::string json) { impl_->telemetry = std::move(json); }

HttpServerStats HttpServer::stats() const { return impl_->stats; }

}  // namespace swiftlet::ground
