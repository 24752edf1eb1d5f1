#include "swiftlet/ground/video_service.h"

#include "swiftlet/ground/steady_clock.h"
#include "swiftlet/link/protocol.h"

namespace swiftlet::ground {

VideoService::VideoService(ports::PosixUdp& socket, VideoReceiverSettings receiver, VideoServiceSettings settings,
                           FrameSink sink)
    : socket_(socket), receiver_(receiver), settings_(settings), sink_(std::move(sink)), thread_([this] { run(); }) {}

VideoService::~VideoService() {
  stop_.store(true);
  thread_.join();
}

VideoSummary VideoService::summary() const {
  std::lock_guard lock(summary_mutex_);
  return summary_;
}

void VideoService::run() {
  std::uint8_t buffer[link::kMaxPacket + 1];
  std::uint32_t encoded = 0;
  while (!stop_.load(std::memory_order_relaxed)) {
    socket_.wait_readable(settings_.wait_ms);
    hal::Endpoint from;
    int received = 0;
    // Bounded per pass, so the reassembler is polled (and frames shown) even under a flood.
    for (; received < 512; ++received) {
      const std::size_t n = socket_.receive(buffer, sizeof buffer - 1, from);
      if (n == hal::kNoDatagram) break;
      receiver_.on_datagram(buffer, n, steady_now_us());  // oversized ones arrive as capacity + 1: rejected
    }
    const bool shown = receiver_.poll(steady_now_us());
    if (shown && viewers_.load(std::memory_order_relaxed) > 0 && sink_) {
      sink_(std::make_shared<const std::vector<std::uint8_t>>(jpeg::encode(receiver_.shown().image, {settings_.quality, true})));
      ++encoded;
    }
    if (!shown && received == 0) continue;
    const std::uint64_t latency = shown ? receiver_.latency_percentile_us(0.5) : 0;
    std::lock_guard lock(summary_mutex_);
    summary_.stats = receiver_.stats();
    summary_.decoder = receiver_.decoder_stats();
    if (shown) summary_.latency_p50_us = latency;
    summary_.frames_encoded = encoded;
  }
}

}  // namespace swiftlet::ground
