#include "swiftlet/video/video_streamer.h"

namespace swiftlet::video {

VideoStreamer::VideoStreamer(hal::Camera& camera, hal::Udp& udp,
                             const VideoStreamerSettings& settings)
    : camera_(camera),
      udp_(udp),
      settings_(settings),
      rate_(camera.expected_fps()),
      chunker_(settings.chunker) {}

bool VideoStreamer::take_rate_notice(char (&text)[link::kMaxStatusText + 1]) {
  if (!rate_notice_) return false;
  rate_notice_ = false;
  for (std::size_t i = 0; i <= link::kMaxStatusText; ++i) text[i] = rate_text_[i];
  return true;
}

void VideoStreamer::finish_current() {
  camera_.release(current_);
  sending_ = false;
}

void VideoStreamer::poll(std::uint32_t now_us) {
  hal::CameraFrame frame;
  while (camera_.grab(frame)) {
    ++stats_.frames_captured;
    hal::CameraFrame evicted;
    if (fifo_.push(frame, evicted)) {
      camera_.release(evicted);
      ++stats_.frames_dropped;
    }
  }
  if (rate_.update(stats_.frames_captured, now_us, rate_text_)) rate_notice_ = true;
  for (std::uint16_t sent = 0; sent < settings_.chunks_per_poll;) {
    if (!sending_) {
      if (!fifo_.pop(current_)) return;
      sending_ = true;
      if (!chunker_.begin_frame(current_.data, current_.size, next_frame_id_,
                                current_.capture_us)) {
        ++stats_.frames_rejected;
        finish_current();
        continue;
      }
      ++next_frame_id_;
    }
    if (chunker_.done()) {
      ++stats_.frames_sent;
      finish_current();
      continue;
    }
    const std::size_t n = chunker_.next_chunk(payload_, sizeof payload_);
    if (n == 0) {  // cannot happen with a payload buffer of kMaxPacket; never spin on it
      finish_current();
      continue;
    }
    ++sent;
    if (!settings_.destination.valid()) continue;
    const std::size_t size = frame_chunk(++sequence_, now_us, payload_, n, packet_, sizeof packet_);
    if (size != 0 && udp_.send(settings_.destination, packet_, size)) {
      ++stats_.chunks_sent;
    } else {
      ++stats_.send_failures;
    }
  }
}

}  // namespace swiftlet::video
