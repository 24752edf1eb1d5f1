// Turns an assembled frame into pixels and a map of which MCUs are real. A complete frame goes
// straight to libjpeg-turbo. A frame with holes is decoded chunk by chunk from the resync
// points (libjpeg-turbo cannot resume mid-scan), its coefficients rendered by libjpeg-turbo;
// the MCUs that could not be decoded are left for concealment. A frame that lost its header
// chunk uses the last header seen with the same hash.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "jpeg_codec.h"
#include "swiftlet/ground/frame_reassembler.h"
#include "swiftlet/video/jpeg_header.h"

namespace swiftlet::ground {

struct DecodedFrame {
  jpeg::Image image;
  std::uint16_t mcus_x = 0, mcus_y = 0;
  std::uint8_t mcu_width = 0, mcu_height = 0;  // pixels
  std::vector<std::uint8_t> mcu_ok;            // mcus_x * mcus_y: decoded from received data
  std::uint32_t mcus_decoded = 0;
  bool whole = false;  // decoded by libjpeg-turbo from a complete frame
  std::uint32_t mcu_count() const { return std::uint32_t{mcus_x} * mcus_y; }
};

struct DecoderStats {
  std::uint32_t frames = 0;
  std::uint32_t whole = 0;            // complete frames decoded by libjpeg-turbo
  std::uint32_t resynced = 0;         // partial frames decoded from resync points
  std::uint32_t undecodable = 0;      // no usable header: nothing but concealment
  std::uint32_t corrupt_runs = 0;     // a run of chunks that stopped on corrupt data
  std::uint32_t resync_mismatches = 0;// a chunk's resync point disagreed with the decode
  std::uint32_t header_from_cache = 0;
};

class FrameDecoder {
 public:
  // False only when nothing could be decoded and no geometry is known (no header ever seen);
  // `out` then is empty.
  bool decode(const AssembledFrame& frame, DecodedFrame& out);

  const DecoderStats& stats() const { return stats_; }
  const std::string& last_error() const { return error_; }

 private:
  bool header_for(const AssembledFrame& frame, const video::JpegHeader*& header);
  void decode_runs(const AssembledFrame& frame, const video::JpegHeader& header, DecodedFrame& out);
  void set_geometry(const video::JpegHeader& header, DecodedFrame& out) const;

  DecoderStats stats_;
  std::string error_;
  video::JpegHeader frame_header_;
  video::JpegHeader cached_header_;
  std::uint32_t cached_hash_ = 0;
  bool have_cached_ = false;
  jpeg::CoefficientPlanes planes_;
  video::CoefficientBlock blocks_[video::kMaxBlocksPerMcu];
};

}  // namespace swiftlet::ground
