#include "swiftlet/video/resync_index.h"

namespace swiftlet::video {

ResyncIndexResult build_resync_index(const std::uint8_t* frame, std::size_t size,
                                     std::size_t chunk_size, JpegHeader& header,
                                     ResyncPoint* points, std::size_t point_count) {
  ResyncIndexResult result;
  for (std::size_t i = 0; i < point_count; ++i) points[i] = ResyncPoint{};
  if (chunk_size == 0 || chunk_size > 8191) {
    result.header = JpegError::kBadSegment;
    return result;
  }
  result.header = parse_jpeg_header(frame, size, header);
  if (result.header != JpegError::kOk) return result;

  ScanDecoder decoder(header, frame, size);
  decoder.seek_to_scan_start();
  std::size_t next_unset = 0;     // chunks before this one already have their point (or none)
  std::size_t next_boundary = 0;  // next_unset * chunk_size
  for (;;) {
    const std::uint32_t mcu = decoder.next_mcu();
    // The exact start is only worth computing when the MCU may begin in a chunk without a
    // point yet; before that, the bytes loaded so far bound it from above.
    const bool may_start_new_chunk = decoder.loaded_until() >= next_boundary;
    std::int16_t dc_before[kMaxComponents] = {};
    if (may_start_new_chunk) {
      // The first MCU of a restart interval starts (after its marker) with zero predictors.
      const bool restarts = header.restart_interval != 0 && mcu % header.restart_interval == 0;
      for (int c = 0; c < kMaxComponents; ++c)
        dc_before[c] = restarts ? 0 : decoder.dc_predictors()[c];
    }
    ScanPosition start;
    const McuStatus status = decoder.decode_mcu(nullptr, may_start_new_chunk ? &start : nullptr);
    if (status != McuStatus::kOk) {
      result.scan = status;
      break;
    }
    ++result.mcus;
    if (!may_start_new_chunk) continue;
    const std::size_t chunk = start.byte / chunk_size;
    if (chunk >= next_unset && chunk < point_count) {
      ResyncPoint& p = points[chunk];
      p.mcu = static_cast<std::uint16_t>(mcu);
      p.bit_offset = static_cast<std::uint16_t>((start.byte - chunk * chunk_size) * 8u + start.bit);
      for (int c = 0; c < kMaxComponents; ++c) p.dc[c] = dc_before[c];
      next_unset = chunk + 1;
      next_boundary = next_unset * chunk_size;
    }
  }
  return result;
}

}  // namespace swiftlet::video
