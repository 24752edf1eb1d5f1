// The per-chunk resynchronisation side-information: for each fixed-size chunk of a JPEG frame,
// where the first MCU that starts in it begins and the DC predictors at that point. With it the
// receiver decodes every chunk that arrived on its own, although the OV5640 writes no restart
// markers (its JPEG registers 0x4400-0x4431 have no restart interval; docs/video.md).
#pragma once

#include <cstddef>
#include <cstdint>

#include "swiftlet/video/jpeg_header.h"
#include "swiftlet/video/scan_decoder.h"

namespace swiftlet::video {

inline constexpr std::uint16_t kNoResyncMcu = 0xFFFF;

struct ResyncPoint {
  std::uint16_t mcu = kNoResyncMcu;  // first MCU starting in the chunk; none: header, or scan error
  std::uint16_t bit_offset = 0;      // its first bit, counted from the chunk's first byte
  std::int16_t dc[kMaxComponents] = {};  // DC predictors before it
  bool operator==(const ResyncPoint&) const = default;
};

struct ResyncIndexResult {
  JpegError header = JpegError::kOk;
  McuStatus scan = McuStatus::kEndOfScan;  // kEndOfScan: every MCU was walked
  std::uint32_t mcus = 0;                  // MCUs walked
  bool ok() const { return header == JpegError::kOk && scan == McuStatus::kEndOfScan; }
};

// Walks the scan of frame[0, size) (Huffman symbols only, no IDCT) and fills points[i] for the
// chunks [i * chunk_size, (i + 1) * chunk_size), i < point_count. `header` is scratch (and the
// parsed header afterwards). Chunks past a scan error keep kNoResyncMcu. chunk_size <= 8191.
ResyncIndexResult build_resync_index(const std::uint8_t* frame, std::size_t size,
                                     std::size_t chunk_size, JpegHeader& header,
                                     ResyncPoint* points, std::size_t point_count);

}  // namespace swiftlet::video
