#pragma once

#include <cstdint>
#include <vector>

namespace swiftlet::ground {

// One frame for the MJPEG viewers. Each part carries X-Frame-Id and, when known, X-Capture-Us:
// when the drone's camera took it, on this station's steady clock (drone_clock.h), so that the
// page can measure camera-to-screen latency (its clock is synchronised over the WebSocket).
struct MjpegFrame {
  std::vector<std::uint8_t> jpeg;
  std::uint32_t frame_id = 0;
  std::uint64_t capture_us = 0;  // 0: unknown
  // The drone's own JPEG, passed through (it arrived whole); false: the concealed frame,
  // re-encoded. With how much of it was concealed.
  bool as_received = false;
  std::uint32_t mcus = 0, mcus_concealed = 0;
};

}  // namespace swiftlet::ground
