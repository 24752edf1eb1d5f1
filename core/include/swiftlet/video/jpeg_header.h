// Baseline JPEG (ITU-T T.81) header parsing: the frame, quantisation and Huffman tables and the
// scan layout, up to the first byte of entropy-coded data. Everything the entropy decoder needs,
// in fixed-size arrays (no heap): the drone's JPEG scanner and the ground's resync decoder share
// it. Supported: 8-bit baseline/extended Huffman (SOF0/SOF1), 1 or 3 components, sampling
// factors 1..2, one interleaved scan, restart intervals. Progressive, arithmetic, 12-bit and
// non-interleaved scans are refused with kUnsupported.
#pragma once

#include <cstddef>
#include <cstdint>

namespace swiftlet::video {

enum class JpegError : std::uint8_t {
  kOk = 0,
  kNotJpeg,      // no SOI
  kTruncated,    // a marker segment runs past the data
  kBadSegment,   // a segment's length or contents are inconsistent
  kBadTable,     // a Huffman or quantisation table violates T.81
  kUnsupported,  // progressive, arithmetic, 12-bit, >3 components, >2x2 sampling, ...
  kNoFrame,      // SOS before SOF, or a scan referencing a missing table
  kTooLarge,     // more MCUs than the resync side-information can index (65534)
};
const char* to_string(JpegError e);

inline constexpr int kHuffmanLookupBits = 9;
inline constexpr int kSkipEndOfBlock = 128;

// One Huffman table (T.81 Annex C) with the decoder's derived tables (Annex F.2.2.3) and a
// 9-bit lookahead table for the common short codes.
struct HuffmanTable {
  bool present = false;
  std::uint8_t symbols[256] = {};
  std::int32_t max_code[18] = {};      // largest code of each length, -1 if none; [17] sentinel
  std::int32_t value_offset[17] = {};  // symbols index = code + value_offset[length]
  // lookup[next 9 bits] = length << 8 | symbol, 0 when the code is longer than 9 bits.
  std::uint16_t lookup[1 << kHuffmanLookupBits] = {};
  // For skipping AC coefficients without their values (the scanner): skip[next 9 bits] =
  // (code length + magnitude bits) << 8 | zig-zag advance (run + 1; 16 for ZRL;
  // kSkipEndOfBlock for end of block, so one comparison tells both it and an overrun apart);
  // 0 when the code is longer than 9 bits or its symbol is invalid for baseline AC.
  std::uint16_t skip[1 << kHuffmanLookupBits] = {};
};

struct JpegComponent {
  std::uint8_t id = 0;
  std::uint8_t h = 1, v = 1;  // sampling factors
  std::uint8_t quant_table = 0;
  std::uint8_t dc_table = 0, ac_table = 0;
};

inline constexpr int kMaxComponents = 3;
inline constexpr int kMaxBlocksPerMcu = 6;  // 2x2 luma + 2 chroma (4:2:0)
inline constexpr std::uint32_t kMaxIndexedMcus = 65534;

struct JpegHeader {
  std::uint16_t width = 0, height = 0;
  std::uint8_t component_count = 0;
  JpegComponent components[kMaxComponents];
  std::uint8_t max_h = 1, max_v = 1;
  std::uint16_t mcus_x = 0, mcus_y = 0;
  std::uint32_t mcu_count = 0;
  // The MCU's blocks in scan order: component index of each (T.81 A.2.3).
  std::uint8_t blocks_per_mcu = 0;
  std::uint8_t block_component[kMaxBlocksPerMcu] = {};
  std::uint16_t restart_interval = 0;  // MCUs per restart interval, 0 = none
  std::uint32_t scan_offset = 0;       // first byte of entropy-coded data
  bool quant_present[4] = {};
  std::uint16_t quant[4][64] = {};  // natural (row-major) order
  HuffmanTable dc[4], ac[4];
};

// Parses from SOI up to and including the (first) SOS. `data` may hold only the header bytes.
JpegError parse_jpeg_header(const std::uint8_t* data, std::size_t size, JpegHeader& out);

// Builds a table from a DHT segment's 16 counts and symbols; false if the counts are invalid.
bool build_huffman_table(const std::uint8_t counts[16], const std::uint8_t* symbols,
                         std::size_t symbol_count, HuffmanTable& out);

// T.81 Figure A.6: zig-zag index -> natural (row-major) index; entries 64..79 guard overruns.
extern const std::uint8_t kZigZagToNatural[80];

}  // namespace swiftlet::video
