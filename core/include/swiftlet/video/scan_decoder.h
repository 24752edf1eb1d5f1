// Huffman decoding of a baseline JPEG scan, MCU by MCU, from any known position (T.81 F.2.2).
// The drone's JPEG scanner runs it without keeping AC coefficients to find where each chunk's
// first MCU begins; the ground station runs it from those positions to decode every received
// chunk on its own. Bounded: fixed state, no heap, never reads at or past `end`.
#pragma once

#include <cstddef>
#include <cstdint>

#include "swiftlet/video/jpeg_header.h"

namespace swiftlet::video {

// A bit position in the frame: raw byte offset (stuffing bytes counted) and bit, 0 = MSB.
struct ScanPosition {
  std::uint32_t byte = 0;
  std::uint8_t bit = 0;
  bool operator==(const ScanPosition&) const = default;
};

enum class McuStatus : std::uint8_t {
  kOk = 0,
  kEndOfData,  // the MCU runs past the available bytes (a missing chunk, or a truncated frame)
  kCorrupt,    // an invalid code, a coefficient index past 63, a DC value out of range, ...
  kEndOfScan,  // every MCU of the image has been decoded
};

using CoefficientBlock = std::int16_t[64];  // quantised, natural order

class ScanDecoder {
 public:
  // Decodes from data[0, end): the frame's bytes, of which only [0, end) are available.
  ScanDecoder(const JpegHeader& header, const std::uint8_t* data, std::size_t end);

  // Starts at MCU `mcu` whose first bit is at `start`, with the DC predictors as they were
  // before it (null: zeros, the start of the scan or of a restart interval).
  void seek(ScanPosition start, std::uint32_t mcu, const std::int16_t* dc_predictors);
  void seek_to_scan_start() { seek({header_.scan_offset, 0}, 0, nullptr); }

  // Decodes the next MCU. `blocks` (blocks_per_mcu blocks) receives its coefficients when not
  // null; null skips the AC values (the scanner's fast path). `start` (optional) receives the
  // position of the MCU's first bit, after any restart marker before it.
  McuStatus decode_mcu(CoefficientBlock* blocks, ScanPosition* start = nullptr);

  std::uint32_t next_mcu() const { return mcu_; }
  const std::int16_t* dc_predictors() const { return dc_; }
  ScanPosition position() const;
  // An upper bound of position().byte, free to read (the raw bytes loaded so far).
  std::size_t loaded_until() const { return next_byte_; }

 private:
  void fill();
  // Tops up the accumulator: Bytes (4, or 5 when bits_ < 25) plain bytes in one step when they
  // hold no 0xFF (no stuffing, no marker: the common case), else fill()'s byte-by-byte rules.
  template <int Bytes = 4>
  void refill() {
    static_assert(Bytes == 4 || Bytes == 5);
    if (!at_marker_ && next_byte_ + Bytes <= end_) {
      const std::uint8_t* p = data_ + next_byte_;
      const std::uint32_t w = (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) |
                              (std::uint32_t{p[2]} << 8) | p[3];
      const std::uint32_t x = ~w;  // a zero byte in x is an 0xFF in w
      if (((x - 0x01010101u) & ~x & 0x80808080u) == 0 && (Bytes == 4 || p[4] != 0xFF)) {
        add_run(static_cast<std::uint32_t>(next_byte_));
        if constexpr (Bytes == 5) {
          acc_ = (acc_ << 40) | (std::uint64_t{w} << 8) | p[4];
        } else {
          acc_ = (acc_ << 32) | w;
        }
        bits_ += 8 * Bytes;
        loaded_ += Bytes;
        next_byte_ += Bytes;
        return;
      }
    }
    fill();
  }
  void consume(int n) { bits_ -= n; }
  std::uint32_t peek(int n) const {
    return static_cast<std::uint32_t>(acc_ >> (bits_ - n)) & ((1u << n) - 1u);
  }
  int decode_symbol(const HuffmanTable& t);
  bool real_bits_exhausted() const { return bits_ < padded_bits_; }
  McuStatus process_restart();
  // The MCU's blocks, keeping the coefficients (kKeep) or skipping the AC values.
  template <bool kKeep>
  McuStatus decode_blocks(CoefficientBlock* blocks);

  const JpegHeader& header_;
  // Per block of the MCU, resolved once: its component and Huffman tables.
  std::uint8_t block_component_[kMaxBlocksPerMcu] = {};
  const HuffmanTable* block_dc_[kMaxBlocksPerMcu] = {};
  const HuffmanTable* block_ac_[kMaxBlocksPerMcu] = {};
  const std::uint8_t* data_;
  std::size_t end_;

  std::size_t next_byte_ = 0;  // next raw byte to load
  std::uint64_t acc_ = 0;      // the low bits_ bits are unread, oldest first
  int bits_ = 0;
  int padded_bits_ = 0;       // zero bits appended past the data or a marker
  bool at_marker_ = false;    // loading stopped at a marker (next_byte_ points at its 0xFF)
  std::uint32_t loaded_ = 0;  // bytes loaded, padding included
  // Where the loaded bytes came from, as runs of consecutive raw bytes: run i starts at loaded
  // byte run_first_[i] and raw offset run_raw_[i]. The accumulator holds at most 8 bytes, so the
  // last 8 runs always cover it (position() is needed once per MCU, the loads per byte).
  std::uint32_t run_first_[8] = {};
  std::uint32_t run_raw_[8] = {};
  std::uint32_t runs_ = 0;
  void add_run(std::uint32_t raw) {
    run_first_[runs_ & 7] = loaded_;
    run_raw_[runs_ & 7] = raw;
    ++runs_;
  }

  std::uint32_t mcu_ = 0;
  bool skip_restart_ = false;  // the MCU we seeked to was recorded after its restart marker
  std::int16_t dc_[kMaxComponents] = {};
};

}  // namespace swiftlet::video
