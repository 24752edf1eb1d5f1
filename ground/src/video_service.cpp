#include "swiftlet/ground/video_service.h"

#include "monotonic_clock.h"
#include "swiftlet/link/framing.h"

namespace swiftlet::ground {

VideoService::VideoService(ports::PosixUdp& socket, VideoReceiverSettings receiver,
                           VideoServiceSettings settings, FrameSink sink)
    : socket_(socket),
      receiver_(receiver),
      settings_(settings),
      sink_(std::move(sink)),
      thread_([this] { run(); }) {}

VideoService::~VideoService() {
  stop_.store(true);
  thread_.join();
}

VideoSummary VideoService::summary() const {
  std::lock_guard lock(summary_mutex_);
  return summary_;
}

void VideoService::set_drone_clock(const DroneClock& clock) {
  std::lock_guard lock(summary_mutex_);
  clock_ = clock;
}

// The figures of one shown frame that need the drone's clock: camera to shown, and the rate at
// which the drone sent frames (frame ids count every frame it sent, lost ones too; capture
// times are its camera's clock), measured over about 1 s.
void VideoService::on_shown(const ShownFrame& f) {
  DroneClock clock;
  {
    std::lock_guard lock(summary_mutex_);
    clock = clock_;
  }
  if (clock.valid()) {
    const std::uint64_t captured = clock.to_ground_us(f.capture_us);
    capture_latencies_.add(f.shown_us > captured ? f.shown_us - captured : 0);
  }
  const std::uint32_t span_us = f.capture_us - rate_first_capture_us_;
  const auto ids = static_cast<std::int32_t>(f.frame_id - rate_first_id_);
  if (!rate_started_ || ids <= 0 ||
      span_us > 10'000'000) {  // first, reordered, or a stream restart
    rate_started_ = true;
    rate_first_id_ = f.frame_id;
    rate_first_capture_us_ = f.capture_us;
    return;
  }
  if (span_us < 1'000'000) return;
  const double fps = static_cast<double>(ids) * 1e6 / static_cast<double>(span_us);
  rate_first_id_ = f.frame_id;
  rate_first_capture_us_ = f.capture_us;
  std::lock_guard lock(summary_mutex_);
  summary_.sent_fps = fps;
}

void VideoService::run() {
  std::uint8_t buffer[link::kMaxPacket + 1];
  std::uint32_t encoded = 0, passed = 0;
  while (!stop_.load(std::memory_order_relaxed)) {
    socket_.wait_readable(settings_.wait_ms);
    hal::Endpoint from;
    int received = 0;
    // Bounded per pass, so the reassembler is polled (and frames shown) even under a flood.
    for (; received < 512; ++received) {
      const std::size_t n = socket_.receive(buffer, sizeof buffer - 1, from);
      if (n == hal::kNoDatagram) break;
      receiver_.on_datagram(
          buffer, n,
          ports::monotonic_us());  // oversized ones arrive as capacity + 1: rejected
    }
    const bool shown = receiver_.poll(ports::monotonic_us());
    if (shown) on_shown(receiver_.shown());
    if (shown && viewers_.load(std::memory_order_relaxed) > 0 && sink_) {
      const ShownFrame& shown_frame = receiver_.shown();
      auto frame = std::make_shared<MjpegFrame>();
      frame->as_received = !shown_frame.received_jpeg.empty();
      if (frame->as_received) {
        frame->jpeg = shown_frame.received_jpeg;  // no decode-encode loss, and no encode cost
        ++passed;
      } else {
        frame->jpeg = jpeg::encode(shown_frame.image, {settings_.quality, true});
        ++encoded;
      }
      frame->frame_id = shown_frame.frame_id;
      frame->mcus = shown_frame.mcus;
      frame->mcus_concealed = shown_frame.mcus_concealed;
      std::uint64_t captured = 0;
      {
        std::lock_guard lock(summary_mutex_);
        if (clock_.valid()) captured = clock_.to_ground_us(receiver_.shown().capture_us);
      }
      frame->capture_us = captured;
      sink_(std::move(frame));
    }
    if (!shown && received == 0) continue;
    const std::uint64_t latency = shown ? receiver_.latency_percentile_us(0.5) : 0;
    const std::uint64_t capture_latency = capture_latencies_.percentile(0.5);
    std::lock_guard lock(summary_mutex_);
    summary_.stats = receiver_.stats();
    summary_.decoder = receiver_.decoder_stats();
    if (shown) summary_.latency_p50_us = latency;
    summary_.capture_latency_p50_us = capture_latency;
    summary_.frames_encoded = encoded;
    summary_.frames_passed = passed;
  }
}

}  // namespace swiftlet::ground
