// CameraRateMonitor: does the camera deliver the frames it should? Counts the frames it hands
// over in windows of kWindowUs and, when a window's rate falls below kSlowFraction of the
// expected rate, words a warning for the ground (a StatusText); when it is back above
// kRecoveredFraction, a note that it is. Exposure, a slow sensor clock or a busy PSRAM bus
// lower an OV sensor's rate without any error; the pilot should hear of it, not guess from a
// jerky picture. Runs in the comms task, beside the video streamer.
#pragma once

#include <cstdint>

#include "swiftlet/link/framing.h"

namespace swiftlet::video {

class CameraRateMonitor {
 public:
  static constexpr std::uint32_t kWindowUs = 5'000'000;
  static constexpr float kSlowFraction = 0.8f;
  static constexpr float kRecoveredFraction = 0.9f;

  // expected_fps <= 0: nothing is expected, nothing is said.
  explicit CameraRateMonitor(float expected_fps) : expected_(expected_fps) {}

  // `frames` the camera's count of frames delivered so far, at `now_us` (the comms clock). True
  // when `text` holds something to tell: the rate fell below, or came back to, what it should.
  bool update(std::uint32_t frames, std::uint32_t now_us, char (&text)[link::kMaxStatusText + 1]);

  float expected_fps() const { return expected_; }
  float measured_fps() const { return measured_; }  // of the last whole window; 0 before one
  bool slow() const { return slow_; }

 private:
  float expected_;
  float measured_ = 0.0f;
  bool started_ = false, slow_ = false;
  std::uint32_t window_start_us_ = 0, window_start_frames_ = 0;
};

}  // namespace swiftlet::video
