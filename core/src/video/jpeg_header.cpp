#include "swiftlet/video/jpeg_header.h"

#include <cstring>

namespace swiftlet::video {

// T.81 Figure A.6, read row by row; the 16 trailing 63s make a corrupt run that overshoots
// index 63 land on a harmless entry instead of outside the block.
const std::uint8_t kZigZagToNatural[80] = {
    0,  1,  8,  16, 9,  2,  3,  10, 17, 24, 32, 25, 18, 11, 4,  5,  12, 19, 26, 33,
    40, 48, 41, 34, 27, 20, 13, 6,  7,  14, 21, 28, 35, 42, 49, 56, 57, 50, 43, 36,
    29, 22, 15, 23, 30, 37, 44, 51, 58, 59, 52, 45, 38, 31, 39, 46, 53, 60, 61, 54,
    47, 55, 62, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63};

const char* to_string(JpegError e) {
  switch (e) {
    case JpegError::kOk:
      return "ok";
    case JpegError::kNotJpeg:
      return "not a JPEG (no SOI marker)";
    case JpegError::kTruncated:
      return "truncated marker segment";
    case JpegError::kBadSegment:
      return "malformed marker segment";
    case JpegError::kBadTable:
      return "invalid Huffman or quantisation table";
    case JpegError::kUnsupported:
      return "unsupported JPEG (only baseline Huffman, 8-bit, 1 or 3 components, one interleaved "
             "scan)";
    case JpegError::kNoFrame:
      return "scan without a frame header or with a missing table";
    case JpegError::kTooLarge:
      return "image has more MCUs than the resync index can address";
  }
  return "unknown JPEG error";
}

bool build_huffman_table(const std::uint8_t counts[16], const std::uint8_t* symbols,
                         std::size_t symbol_count, HuffmanTable& out) {
  out = HuffmanTable{};
  std::size_t total = 0;
  for (int i = 0; i < 16; ++i) total += counts[i];
  if (total == 0 || total > 256 || total != symbol_count) return false;
  std::memcpy(out.symbols, symbols, total);

  // Annex C.2 code generation and F.2.2.3 MAXCODE / VALPTR-MINCODE.
  std::int32_t code = 0;
  std::int32_t index = 0;
  for (int length = 1; length <= 16; ++length) {
    const int n = counts[length - 1];
    if (n == 0) {
      out.max_code[length] = -1;
    } else {
      out.value_offset[length] = index - code;
      for (int i = 0; i < n; ++i, ++code, ++index) {
        // The codes of one length must fit in it, and the all-ones code is reserved (C.2;
        // libjpeg rejects it too). Checked before the code indexes the lookup table.
        if (code >= (std::int32_t{1} << length) - 1) return false;
        if (length <= kHuffmanLookupBits) {
          const int shift = kHuffmanLookupBits - length;
          const int first = code << shift;
          const auto entry = static_cast<std::uint16_t>((length << 8) | out.symbols[index]);
          const int symbol = out.symbols[index], run = symbol >> 4, magnitude = symbol & 15;
          const bool valid_ac = magnitude <= 10 && (magnitude != 0 || run == 0 || run == 15);
          const int advance = magnitude == 0 ? (run == 15 ? 16 : kSkipEndOfBlock) : run + 1;
          const auto skip =
              static_cast<std::uint16_t>(valid_ac ? ((length + magnitude) << 8) | advance : 0);
          for (int j = 0; j < (1 << shift); ++j) {
            out.lookup[first + j] = entry;
            out.skip[first + j] = skip;
          }
        }
      }
      out.max_code[length] = code - 1;
    }
    code <<= 1;
  }
  out.max_code[17] = 0x7fffffff;  // ends the decoder's slow search
  out.present = true;
  return true;
}

namespace {

class SegmentReader {
 public:
  SegmentReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool has(std::size_t n) const { return n <= size_ - pos_; }
  std::uint8_t u8() { return data_[pos_++]; }
  std::uint16_t u16() {
    const auto v = static_cast<std::uint16_t>((data_[pos_] << 8) | data_[pos_ + 1]);
    pos_ += 2;
    return v;
  }
  const std::uint8_t* here() const { return data_ + pos_; }
  void skip(std::size_t n) { pos_ += n; }
  std::size_t position() const { return pos_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

JpegError parse_dqt(SegmentReader r, JpegHeader& h) {
  while (r.has(1)) {
    const std::uint8_t pq_tq = r.u8();
    const int precision = pq_tq >> 4, id = pq_tq & 15;
    if (precision > 1 || id > 3) return JpegError::kBadTable;
    if (!r.has(precision ? 128u : 64u)) return JpegError::kBadSegment;
    for (int k = 0; k < 64; ++k) {
      const std::uint16_t q = precision ? r.u16() : r.u8();
      if (q == 0) return JpegError::kBadTable;
      h.quant[id][kZigZagToNatural[k]] = q;
    }
    h.quant_present[id] = true;
  }
  return JpegError::kOk;
}

JpegError parse_dht(SegmentReader r, JpegHeader& h) {
  while (r.has(1)) {
    const std::uint8_t tc_th = r.u8();
    const int table_class = tc_th >> 4, id = tc_th & 15;
    if (table_class > 1 || id > 3 || !r.has(16)) return JpegError::kBadTable;
    std::uint8_t counts[16];
    std::size_t total = 0;
    for (auto& c : counts) total += (c = r.u8());
    if (!r.has(total)) return JpegError::kBadSegment;
    HuffmanTable& t = table_class == 0 ? h.dc[id] : h.ac[id];
    if (!build_huffman_table(counts, r.here(), total, t)) return JpegError::kBadTable;
    r.skip(total);
  }
  return JpegError::kOk;
}

JpegError parse_sof(SegmentReader r, std::size_t length, JpegHeader& h) {
  if (!r.has(6)) return JpegError::kBadSegment;
  if (r.u8() != 8) return JpegError::kUnsupported;  // sample precision
  h.height = r.u16();
  h.width = r.u16();
  const int n = r.u8();
  if (h.height == 0) return JpegError::kUnsupported;  // height by DNL marker
  if (h.width == 0) return JpegError::kBadSegment;
  if (n != 1 && n != kMaxComponents) return JpegError::kUnsupported;
  if (length != 8u + 3u * static_cast<unsigned>(n)) return JpegError::kBadSegment;
  h.component_count = static_cast<std::uint8_t>(n);
  h.max_h = h.max_v = 1;
  for (int i = 0; i < n; ++i) {
    JpegComponent& c = h.components[i];
    c.id = r.u8();
    const std::uint8_t hv = r.u8();
    c.h = hv >> 4;
    c.v = hv & 15;
    c.quant_table = r.u8();
    if (c.h < 1 || c.h > 2 || c.v < 1 || c.v > 2 || c.quant_table > 3)
      return JpegError::kUnsupported;
    if (c.h > h.max_h) h.max_h = c.h;
    if (c.v > h.max_v) h.max_v = c.v;
  }
  return JpegError::kOk;
}

JpegError parse_sos(SegmentReader r, std::size_t length, JpegHeader& h) {
  if (h.component_count == 0) return JpegError::kNoFrame;
  if (!r.has(1)) return JpegError::kBadSegment;
  const int n = r.u8();
  if (n != h.component_count) return JpegError::kUnsupported;  // one interleaved scan only
  if (length != 6u + 2u * static_cast<unsigned>(n)) return JpegError::kBadSegment;
  for (int i = 0; i < n; ++i) {
    const std::uint8_t id = r.u8();
    const std::uint8_t tables = r.u8();
    if (h.components[i].id != id) return JpegError::kUnsupported;  // scan order = frame order
    h.components[i].dc_table = tables >> 4;
    h.components[i].ac_table = tables & 15;
    const JpegComponent& c = h.components[i];
    if (c.dc_table > 3 || c.ac_table > 3) return JpegError::kBadSegment;
    if (!h.dc[c.dc_table].present || !h.ac[c.ac_table].present || !h.quant_present[c.quant_table]) {
      return JpegError::kNoFrame;
    }
  }
  const std::uint8_t ss = r.u8(), se = r.u8(), ah_al = r.u8();
  if (ss != 0 || se != 63 || ah_al != 0) return JpegError::kUnsupported;  // sequential only

  // MCU geometry (T.81 A.2): a single-component scan is non-interleaved, one block per MCU.
  if (n == 1) {
    h.components[0].h = h.components[0].v = 1;
    h.max_h = h.max_v = 1;
  }
  const unsigned mcu_w = 8u * h.max_h, mcu_h = 8u * h.max_v;
  h.mcus_x = static_cast<std::uint16_t>((h.width + mcu_w - 1) / mcu_w);
  h.mcus_y = static_cast<std::uint16_t>((h.height + mcu_h - 1) / mcu_h);
  h.mcu_count = std::uint32_t{h.mcus_x} * h.mcus_y;
  h.blocks_per_mcu = 0;
  for (int i = 0; i < n; ++i) {
    const int blocks = h.components[i].h * h.components[i].v;
    for (int b = 0; b < blocks; ++b) {
      if (h.blocks_per_mcu == kMaxBlocksPerMcu) return JpegError::kUnsupported;
      h.block_component[h.blocks_per_mcu++] = static_cast<std::uint8_t>(i);
    }
  }
  if (h.mcu_count > kMaxIndexedMcus) return JpegError::kTooLarge;
  return JpegError::kOk;
}

}  // namespace

JpegError parse_jpeg_header(const std::uint8_t* data, std::size_t size, JpegHeader& out) {
  out = JpegHeader{};
  if (size < 4 || data[0] != 0xFF || data[1] != 0xD8) return JpegError::kNotJpeg;
  std::size_t pos = 2;
  bool have_frame = false;
  for (;;) {
    // A marker: 0xFF, optional 0xFF fill bytes, the code (B.1.1.2).
    if (pos >= size) return JpegError::kTruncated;
    if (data[pos] != 0xFF) return JpegError::kBadSegment;
    while (pos < size && data[pos] == 0xFF) ++pos;
    if (pos >= size) return JpegError::kTruncated;
    const std::uint8_t marker = data[pos++];
    if (marker == 0xD9) return JpegError::kNoFrame;                      // EOI before SOS
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // TEM, RSTn: no length
    if (size - pos < 2) return JpegError::kTruncated;
    const std::size_t length = (std::size_t{data[pos]} << 8) | data[pos + 1];
    if (length < 2) return JpegError::kBadSegment;
    if (length > size - pos) return JpegError::kTruncated;
    SegmentReader segment(data + pos + 2, length - 2);
    JpegError e = JpegError::kOk;
    switch (marker) {
      case 0xC0:
      case 0xC1:
        if (have_frame) return JpegError::kBadSegment;
        e = parse_sof(segment, length, out);
        have_frame = true;
        break;
      case 0xC2:
      case 0xC3:
      case 0xC5:
      case 0xC6:
      case 0xC7:
      case 0xC9:
      case 0xCA:
      case 0xCB:
      case 0xCC:
      case 0xCD:
      case 0xCE:
      case 0xCF:
        return JpegError::kUnsupported;  // progressive, lossless, hierarchical, arithmetic
      case 0xC4:
        e = parse_dht(segment, out);
        break;
      case 0xDB:
        e = parse_dqt(segment, out);
        break;
      case 0xDD:
        if (length != 4) return JpegError::kBadSegment;
        out.restart_interval = segment.u16();
        break;
      case 0xDA:
        if (!have_frame) return JpegError::kNoFrame;
        e = parse_sos(segment, length, out);
        if (e != JpegError::kOk) return e;
        out.scan_offset = static_cast<std::uint32_t>(pos + length);
        return JpegError::kOk;
      default:
        break;  // APPn, COM, DNL-free others: skipped
    }
    if (e != JpegError::kOk) return e;
    pos += length;
  }
}

}  // namespace swiftlet::video
