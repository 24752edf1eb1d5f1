// Shared by the video tests: the benchmark's synthetic frames, encoded like the OV5640.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "jpeg_codec.h"
#include "swiftlet/link/framing.h"
#include "swiftlet/sim/camera_scene.h"
#include "swiftlet/video/chunker.h"

namespace swiftlet::testing {

inline std::vector<std::uint8_t> panning_jpeg(int index, const jpeg::EncodeOptions& options = {},
                                              jpeg::Image* original = nullptr) {
  jpeg::Image image;
  sim::render_panning_frame(index, image);
  if (original) *original = image;
  return jpeg::encode(image, options);
}

inline jpeg::Image decode_or_die(const std::vector<std::uint8_t>& jpeg_bytes) {
  jpeg::Image out;
  jpeg::decode(jpeg_bytes.data(), jpeg_bytes.size(), out);
  return out;
}

// One frame as the drone sends it: chunked (with resync side-information) and framed unsigned.
// capture_us: the drone's clock when the camera took it; by default id x 40 ms (25 FPS).
inline std::vector<std::vector<std::uint8_t>> datagrams_for(
    const std::vector<std::uint8_t>& f, std::uint32_t id, video::ChunkerSettings s = {},
    std::optional<std::uint32_t> capture_us = {}) {
  video::VideoChunker chunker(s);
  EXPECT_TRUE(chunker.begin_frame(f.data(), f.size(), id, capture_us.value_or(id * 40000)));
  std::vector<std::vector<std::uint8_t>> out;
  std::uint8_t payload[link::kMaxPacket], packet[link::kMaxPacket];
  while (!chunker.done()) {
    const std::size_t n = chunker.next_chunk(payload, sizeof payload);
    const std::size_t size = video::frame_chunk(0, 0, payload, n, packet, sizeof packet);
    out.emplace_back(packet, packet + size);
  }
  return out;
}

// A small JPEG whose frame header claims another size (SOF0's height and width, T.81 B.2.2):
// a few KB that would make a receiver decode and conceal width x height pixels.
inline std::vector<std::uint8_t> jpeg_claiming_size(std::uint16_t width, std::uint16_t height) {
  jpeg::Image small;
  small.width = 16;
  small.height = 16;
  small.rgb.assign(16 * 16 * 3, 100);
  std::vector<std::uint8_t> j = jpeg::encode(small, {});
  for (std::size_t i = 0; i + 9 < j.size(); ++i) {
    if (j[i] == 0xFF && j[i + 1] == 0xC0) {
      j[i + 5] = static_cast<std::uint8_t>(height >> 8);
      j[i + 6] = static_cast<std::uint8_t>(height);
      j[i + 7] = static_cast<std::uint8_t>(width >> 8);
      j[i + 8] = static_cast<std::uint8_t>(width);
      break;
    }
  }
  return j;
}

}  // namespace swiftlet::testing
