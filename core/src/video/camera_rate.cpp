#include "swiftlet/video/camera_rate.h"

namespace swiftlet::video {

namespace {

// Appends to a status text, cut at its capacity (no printf: the core has no libc formatting).
struct TextWriter {
  char (&text)[link::kMaxStatusText + 1];
  std::size_t n = 0;
  void put(const char* s) {
    for (; *s != '\0' && n < link::kMaxStatusText; ++s) text[n++] = *s;
    text[n] = '\0';
  }
  // A non-negative value with one decimal: 12.3
  void put_tenths(float v) {
    const auto tenths = static_cast<std::uint32_t>(v * 10.0f + 0.5f);
    char digits[12];
    int d = 0;
    std::uint32_t whole = tenths / 10;
    do {
      digits[d++] = static_cast<char>('0' + whole % 10);
      whole /= 10;
    } while (whole != 0 && d < 10);
    char out[16];
    int o = 0;
    while (d > 0) out[o++] = digits[--d];
    out[o++] = '.';
    out[o++] = static_cast<char>('0' + tenths % 10);
    out[o] = '\0';
    put(out);
  }
};

}  // namespace

bool CameraRateMonitor::update(std::uint32_t frames, std::uint32_t now_us, char (&text)[link::kMaxStatusText + 1]) {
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
  measured_ = static_cast<float>(frames - window_start_frames_) * 1e6f / static_cast<float>(elapsed);
  window_start_us_ = now_us;
  window_start_frames_ = frames;
  const bool was_slow = slow_;
  if (!slow_ && measured_ < kSlowFraction * expected_) slow_ = true;
  if (slow_ && measured_ >= kRecoveredFraction * expected_) slow_ = false;
  if (slow_ == was_slow) return false;
  TextWriter w{text};
  w.put("camera: ");
  w.put_tenths(measured_);
  w.put(slow_ ? " FPS, fewer than the " : " FPS, back to the ");
  w.put_tenths(expected_);
  w.put(slow_ ? " expected (exposure, sensor clock or PSRAM bus?)" : " expected");
  return true;
}

}  // namespace swiftlet::video
