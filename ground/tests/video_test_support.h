// Shared by the video tests: the benchmark's synthetic frames, encoded like the OV5640.
#pragma once

#include <cstdint>
#include <vector>

#include "jpeg_codec.h"
#include "swiftlet/sim/camera_scene.h"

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

}  // namespace swiftlet::testing
