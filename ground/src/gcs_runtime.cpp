#include "swiftlet/ground/gcs_runtime.h"

#include <chrono>
#include <csignal>
#include <future>
#include <stdexcept>

#include <boost/asio/post.hpp>

#include "monotonic_clock.h"

namespace swiftlet::ground {

namespace asio = boost::asio;

GcsRuntime::GcsRuntime(const link::MessageAuthenticator& mac, GcsSettings settings)
    : s_(std::move(settings)) {
  if (!link_udp_.open(s_.link_bind)) throw std::runtime_error("link socket: " + link_udp_.error());
  if (!video_udp_.open(s_.video_bind))
    throw std::runtime_error("video port: " + video_udp_.error());
  link_ = std::make_unique<GroundLink>(link_udp_, mac, s_.drone, s_.counter_start);
  link_->set_wants_video(true);  // this process runs the video receiver
  try {
    server_ = std::make_unique<HttpServer>(io_, s_.http);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("cannot serve on ") + s_.http.address + ":" +
                             std::to_string(s_.http.port) + ": " + e.what());
  }
  hub_ = std::make_unique<Hub>(*link_, ports::monotonic_us, s_.hub);
  station_ = std::make_unique<GroundStation>(*hub_, *server_);
  Hub* hub = hub_.get();
  video_ = std::make_unique<VideoService>(
      video_udp_, s_.video, s_.video_service, [this, hub](std::shared_ptr<const MjpegFrame> frame) {
        asio::post(io_, [hub, frame = std::move(frame)]() mutable {
          hub->publish_frame(std::move(frame));
        });
      });
  timer_ = std::make_unique<asio::steady_timer>(io_);
  if (s_.stop_on_signals) {
    signals_ = std::make_unique<asio::signal_set>(io_, SIGINT, SIGTERM);
    signals_->async_wait([this](const boost::system::error_code& ec, int) {
      if (!ec) io_.stop();
    });
  }
}

GcsRuntime::~GcsRuntime() {
  video_.reset();  // no more frames posted
  station_.reset();
  hub_.reset();
  server_.reset();
}

std::uint16_t GcsRuntime::http_port() const { return server_->port(); }

void GcsRuntime::tick() {
  // A failure in one tick (a bug, memory) is counted and the loop goes on: the ground station
  // must not end mid-flight.
  try {
    hub_->set_video(video_->summary());
    hub_->tick();
    video_->set_viewers(hub_->frames_wanted() ? 1 : 0);
    if (++ticks_ % 50 == 0) video_->set_drone_clock(link_->drone_clock());  // ~10 times a second
  } catch (const std::exception&) {
    ++tick_errors_;
  }
  if (stop_at_us_ != 0 && ports::monotonic_us() >= stop_at_us_) {
    io_.stop();
    return;
  }
  timer_->expires_after(std::chrono::milliseconds(s_.tick_ms));
  timer_->async_wait([this](const boost::system::error_code& ec) {
    if (!ec) tick();
  });
}

void GcsRuntime::run(double seconds) {
  stop_at_us_ =
      seconds > 0.0 ? ports::monotonic_us() + static_cast<std::uint64_t>(seconds * 1e6) : 0;
  running_ = true;
  asio::post(io_, [this] { tick(); });
  io_.run();
  running_ = false;
  io_.restart();
}

void GcsRuntime::stop() { io_.stop(); }

GcsStats GcsRuntime::stats() {
  auto collect = [this] {
    return GcsStats{server_->stats(), hub_->stats(),     station_->stats(),
                    link_->stats(),   video_->summary(), tick_errors_};
  };
  if (!running_) return collect();
  std::promise<GcsStats> p;
  asio::post(io_, [&] { p.set_value(collect()); });
  return p.get_future().get();
}

}  // namespace swiftlet::ground
