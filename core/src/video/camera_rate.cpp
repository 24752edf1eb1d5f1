#include "swiftlet/video/camera_rate.h"

#include "swiftlet/text/text_writer.h"

namespace swiftlet::video {

bool CameraRateMonitor::update(std::uint32_t frames, std::uint32_t now_us,
                               char (&text)[link::kMaxStatusText + 1]) {
  if (expected_ <= 0.0f) return false;
  if (!started_) {  // from the first frame: a camera that takes a second to start is not slow
    if (frames == 0) return false;
    started_ = true;
    window_start_us_ = now_us;
    window_start_frames_ = frames;
    return false;
  }
  const std::uint32_t elapsed = now_us - window_start_us_;  // wraps with the 32-bit clock
  if (elapsed < kWindowUs) return false;
  measured_ =
      static_cast<float>(frames - window_start_frames_) * 1e6f / static_cast<float>(elapsed);
  window_start_us_ = now_us;
  window_start_frames_ = frames;
  const bool was_slow = slow_;
  if (!slow_ && measured_ < kSlowFraction * expected_) slow_ = true;
  if (slow_ && measured_ >= kRecoveredFraction * expected_) slow_ = false;
  if (slow_ == was_slow) return false;
  TextWriter(text)
      .put("camera: ")
      .put_fixed(measured_, 1)
      .put(slow_ ? " FPS, fewer than the " : " FPS, back to the ")
      .put_fixed(expected_, 1)
      .put(slow_ ? " expected (exposure, sensor clock or PSRAM bus?)" : " expected");
  return true;
}

}  // namespace swiftlet::video
