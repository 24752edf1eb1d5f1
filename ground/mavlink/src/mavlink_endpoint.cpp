#include "swiftlet/mavlink/mavlink_endpoint.h"

#include <array>
#include <chrono>
#include <stdexcept>

#include <boost/asio/ip/udp.hpp>
#include <boost/asio/steady_timer.hpp>

namespace swiftlet::mavlink {

namespace asio = boost::asio;
using asio::ip::udp;

namespace {

constexpr auto kTickPeriod = std::chrono::milliseconds(5);

udp::endpoint to_asio(const hal::Endpoint& e) { return {asio::ip::address_v4(e.ipv4), e.port}; }

hal::Endpoint from_asio(const udp::endpoint& e) {
  return {e.address().is_v4() ? e.address().to_v4().to_uint() : 0u, e.port()};
}

std::uint64_t unix_now_us() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

}  // namespace

struct MavlinkEndpoint::Impl {
  udp::socket socket;
  asio::steady_timer timer;
  std::unique_ptr<MavlinkVehicle> vehicle;
  std::array<std::uint8_t, 2048> buffer{};
  udp::endpoint from;
  EndpointStats stats;
  bool stopping = false;

  Impl(asio::io_context& io) : socket(io), timer(io) {}

  void receive() {
    socket.async_receive_from(asio::buffer(buffer), from,
                              [this](const boost::system::error_code& ec, std::size_t n) {
                                if (ec == asio::error::operation_aborted || stopping) return;
                                if (!ec && from.address().is_v4()) {
                                  ++stats.datagrams;
                                  vehicle->on_datagram(from_asio(from), buffer.data(), n);
                                }
                                receive();
                              });
  }

  void tick() {
    timer.expires_after(kTickPeriod);
    timer.async_wait([this](const boost::system::error_code& ec) {
      if (ec || stopping) return;
      vehicle->tick();
      tick();
    });
  }
};

MavlinkEndpoint::MavlinkEndpoint(ground::Hub& hub, asio::io_context& io, EndpointSettings s)
    : impl_(std::make_unique<Impl>(io)) {
  Impl& d = *impl_;
  boost::system::error_code ec;
  d.socket.open(udp::v4(), ec);
  if (!ec) d.socket.bind(to_asio(s.listen), ec);
  if (ec) {
    throw std::runtime_error("MAVLink: cannot listen on " +
                             to_asio(s.listen).address().to_string() + ":" +
                             std::to_string(s.listen.port) + ": " + ec.message());
  }
  d.vehicle = std::make_unique<MavlinkVehicle>(
      hub, std::move(s.vehicle),
      [&d](const hal::Endpoint& to, const std::uint8_t* data, std::size_t size) {
        boost::system::error_code e;
        d.socket.send_to(asio::buffer(data, size), to_asio(to), 0, e);
        if (e)
          ++d.stats.send_errors;  // a target nobody listens on (ICMP refused) is no error of ours
      },
      unix_now_us);
  d.receive();
  d.tick();
}

MavlinkEndpoint::~MavlinkEndpoint() {
  Impl& d = *impl_;
  d.stopping = true;
  boost::system::error_code ec;
  d.timer.cancel();
  d.socket.close(ec);
  // Handlers still queued see `stopping`... but they would run after Impl is gone: the owner
  // destroys the endpoint only after the event loop has stopped (GcsRuntime::run returned).
}

std::uint16_t MavlinkEndpoint::port() const {
  boost::system::error_code ec;
  return impl_->socket.local_endpoint(ec).port();
}

EndpointStats MavlinkEndpoint::stats() const {
  EndpointStats s = impl_->stats;
  s.vehicle = impl_->vehicle->stats();
  return s;
}

}  // namespace swiftlet::mavlink
