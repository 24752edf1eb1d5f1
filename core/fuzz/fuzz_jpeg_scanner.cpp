// libFuzzer target for the portable JPEG code the drone runs on camera frames: header parsing,
// the resync index and the entropy decoder (from the scan start and from every resync point,
// with the data cut short). Byte 0 picks the chunk size.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "swiftlet/video/jpeg_header.h"
#include "swiftlet/video/resync_index.h"
#include "swiftlet/video/scan_decoder.h"

using namespace swiftlet::video;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t chunk = 64 + (std::size_t{data[0]} << 2);
  data += 1;
  size -= 1;
  static JpegHeader header;
  std::vector<ResyncPoint> points((size + chunk - 1) / chunk);
  const ResyncIndexResult r =
      build_resync_index(data, size, chunk, header, points.data(), points.size());
  if (r.header != JpegError::kOk) return 0;
  static CoefficientBlock blocks[kMaxBlocksPerMcu];
  ScanDecoder full(header, data, size);
  full.seek_to_scan_start();
  std::uint32_t n = 0;
  while (full.decode_mcu(blocks) == McuStatus::kOk) {
    if (++n > header.mcu_count) __builtin_trap();  // decode_mcu must stop at the last MCU
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].mcu == kNoResyncMcu) continue;
    const std::size_t end = std::min(size, (i + 1) * chunk);
    ScanDecoder d(header, data, end);
    d.seek({static_cast<std::uint32_t>(i * chunk + points[i].bit_offset / 8u),
            static_cast<std::uint8_t>(points[i].bit_offset % 8u)},
           points[i].mcu, points[i].dc);
    while (d.decode_mcu(i % 2 ? blocks : nullptr) == McuStatus::kOk) {
    }
    if (d.position().byte > end) __builtin_trap();  // never past the available bytes
  }
  return 0;
}
