// libjpeg-turbo behind a small C++ surface (host): encode like the OV5640, decode, read the
// quantised coefficients (the tests' oracle), and render coefficients to pixels by writing them
// as a JPEG and decoding it, so every pixel the ground shows comes out of libjpeg-turbo's IDCT,
// upsampling and colour conversion. Errors come back as messages, never as exit().
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "swiftlet/video/jpeg_header.h"

namespace swiftlet::jpeg {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major RGB888
  bool empty() const { return rgb.empty(); }
};

struct EncodeOptions {
  int quality = 50;
  // 4:2:2 (chroma halved horizontally) as the OV5640 writes it; false: 4:2:0.
  bool subsample_422 = true;
  bool grayscale = false;
  unsigned restart_interval = 0;  // MCUs; the OV5640 cannot write restart markers (0)
  bool progressive = false;       // not the camera's format: for tests of the refusal
  bool optimize_huffman = false;  // per-image Huffman tables (other code lengths, for tests)
};

// Baseline, standard (Annex K) Huffman tables, no restart markers: the OV5640's format.
std::vector<std::uint8_t> encode(const Image& image, const EncodeOptions& options = {});

// Decodes a complete JPEG (islow IDCT, fancy upsampling). False with `error` set on failure.
bool decode(const std::uint8_t* data, std::size_t size, Image& out, std::string* error = nullptr);

// Quantised coefficients, one plane per component, blocks row-major, each 64 in natural order.
struct CoefficientPlanes {
  int components = 0;
  int blocks_w[video::kMaxComponents] = {};
  int blocks_h[video::kMaxComponents] = {};
  std::vector<std::int16_t> plane[video::kMaxComponents];
  std::size_t blocks(int c) const {
    return static_cast<std::size_t>(blocks_w[c]) * static_cast<std::size_t>(blocks_h[c]);
  }
  std::size_t offset(int c, int bx, int by) const {
    return (static_cast<std::size_t>(by) * static_cast<std::size_t>(blocks_w[c]) +
            static_cast<std::size_t>(bx)) *
           64;
  }
  std::int16_t* block(int c, int bx, int by) { return plane[c].data() + offset(c, bx, by); }
  const std::int16_t* block(int c, int bx, int by) const {
    return plane[c].data() + offset(c, bx, by);
  }
};

// Planes sized for `header`: every block of every MCU (edge padding included).
void allocate_planes(const video::JpegHeader& header, CoefficientPlanes& planes);

// libjpeg-turbo's own entropy decode of a complete JPEG.
bool read_coefficients(const std::uint8_t* data, std::size_t size, CoefficientPlanes& out,
                       std::string* error = nullptr);

// Pixels for coefficients laid out by `header` (its quantisation tables and sampling).
bool render(const video::JpegHeader& header, const CoefficientPlanes& planes, Image& out,
            std::string* error = nullptr);

}  // namespace swiftlet::jpeg
