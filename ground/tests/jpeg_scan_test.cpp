// The portable JPEG entropy decoder and resync index against libjpeg-turbo as the oracle.
#include <cstring>

#include <gtest/gtest.h>

#include "jpeg_codec.h"
#include "swiftlet/video/jpeg_header.h"
#include "swiftlet/video/resync_index.h"
#include "swiftlet/video/scan_decoder.h"
#include "video_test_support.h"

namespace swiftlet::video {
namespace {

using jpeg::CoefficientPlanes;

// Decodes every MCU from the scan start into planes laid out like libjpeg's.
McuStatus decode_all(const JpegHeader& h, const std::vector<std::uint8_t>& f,
                     CoefficientPlanes& planes) {
  jpeg::allocate_planes(h, planes);
  ScanDecoder d(h, f.data(), f.size());
  d.seek_to_scan_start();
  CoefficientBlock blocks[kMaxBlocksPerMcu];
  for (;;) {
    const std::uint32_t m = d.next_mcu();
    const McuStatus s = d.decode_mcu(blocks);
    if (s != McuStatus::kOk) return s;
    int idx[kMaxComponents] = {};
    for (int b = 0; b < h.blocks_per_mcu; ++b) {
      const int c = h.block_component[b];
      const int i = idx[c]++;
      const int bx = static_cast<int>(m % h.mcus_x) * h.components[c].h + i % h.components[c].h;
      const int by = static_cast<int>(m / h.mcus_x) * h.components[c].v + i / h.components[c].h;
      std::memcpy(planes.block(c, bx, by), blocks[b], sizeof(CoefficientBlock));
    }
  }
}

void expect_same_coefficients(const jpeg::EncodeOptions& options) {
  const auto f = testing::panning_jpeg(7, options);
  JpegHeader h;
  ASSERT_EQ(parse_jpeg_header(f.data(), f.size(), h), JpegError::kOk);
  CoefficientPlanes ours, oracle;
  ASSERT_EQ(decode_all(h, f, ours), McuStatus::kEndOfScan);
  ASSERT_TRUE(jpeg::read_coefficients(f.data(), f.size(), oracle));
  ASSERT_EQ(ours.components, oracle.components);
  for (int c = 0; c < ours.components; ++c) {
    // libjpeg's arrays may be padded further than whole MCUs; compare the MCU-covered blocks.
    for (int by = 0; by < std::min(ours.blocks_h[c], oracle.blocks_h[c]); ++by)
      for (int bx = 0; bx < std::min(ours.blocks_w[c], oracle.blocks_w[c]); ++bx)
        ASSERT_EQ(std::memcmp(ours.block(c, bx, by), oracle.block(c, bx, by), 128), 0)
            << "component " << c << " block " << bx << "," << by;
  }
}

TEST(JpegScan, CoefficientsEqualLibjpegTurbo422) { expect_same_coefficients({}); }
TEST(JpegScan, CoefficientsEqualLibjpegTurbo420) {
  jpeg::EncodeOptions o;
  o.subsample_422 = false;
  o.quality = 80;
  expect_same_coefficients(o);
}
TEST(JpegScan, CoefficientsEqualLibjpegTurboGrayscale) {
  jpeg::EncodeOptions o;
  o.grayscale = true;
  expect_same_coefficients(o);
}
TEST(JpegScan, CoefficientsEqualLibjpegTurboWithRestartMarkers) {
  jpeg::EncodeOptions o;
  o.restart_interval = 7;
  expect_same_coefficients(o);
}

TEST(JpegScan, HeaderOfTheCameraFormat) {
  const auto f = testing::panning_jpeg(0);
  JpegHeader h;
  ASSERT_EQ(parse_jpeg_header(f.data(), f.size(), h), JpegError::kOk);
  EXPECT_EQ(h.width, 640);
  EXPECT_EQ(h.height, 480);
  EXPECT_EQ(h.component_count, 3);
  EXPECT_EQ(h.max_h, 2);
  EXPECT_EQ(h.max_v, 1);
  EXPECT_EQ(h.mcu_count, 40u * 60u);
  EXPECT_EQ(h.blocks_per_mcu, 4);
  EXPECT_EQ(h.restart_interval, 0);
  EXPECT_GT(f.size(), 8000u);  // the OV5640's 8-25 KB range at VGA (docs/video.md)
  EXPECT_LT(f.size(), 25000u);
}

TEST(JpegScan, RefusesWhatItCannotDecode) {
  JpegHeader h;
  jpeg::EncodeOptions progressive;
  progressive.progressive = true;
  const auto p = testing::panning_jpeg(0, progressive);
  EXPECT_EQ(parse_jpeg_header(p.data(), p.size(), h), JpegError::kUnsupported);
  const std::uint8_t not_jpeg[] = {0x89, 'P', 'N', 'G', 0, 0};
  EXPECT_EQ(parse_jpeg_header(not_jpeg, sizeof not_jpeg, h), JpegError::kNotJpeg);
  // Every truncation of the header is an error, never a read past the end.
  const auto f = testing::panning_jpeg(0);
  ASSERT_EQ(parse_jpeg_header(f.data(), f.size(), h), JpegError::kOk);
  const std::size_t header = h.scan_offset;
  for (std::size_t n = 0; n < header; ++n) {
    std::vector<std::uint8_t> cut(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(n));
    EXPECT_NE(parse_jpeg_header(cut.data(), cut.size(), h), JpegError::kOk) << n;
  }
}

TEST(JpegScan, RejectsInvalidHuffmanTables) {
  HuffmanTable t;
  std::uint8_t counts[16] = {3};  // three codes of length 1
  const std::uint8_t symbols[3] = {0, 1, 2};
  EXPECT_FALSE(build_huffman_table(counts, symbols, 3, t));
  std::uint8_t one[16] = {0, 1};
  EXPECT_TRUE(build_huffman_table(one, symbols, 1, t));
  EXPECT_FALSE(build_huffman_table(one, symbols, 2, t));  // count/symbol mismatch
}

void expect_every_chunk_resumes(const jpeg::EncodeOptions& options);

TEST(ResyncIndex, EveryChunkResumesToTheSameCoefficients) { expect_every_chunk_resumes({}); }
TEST(ResyncIndex, EveryChunkResumesWithOptimisedHuffmanTables) {
  jpeg::EncodeOptions o;
  o.optimize_huffman = true;  // other code lengths: exercises the scanner's long-code path
  o.quality = 85;
  expect_every_chunk_resumes(o);
}

void expect_every_chunk_resumes(const jpeg::EncodeOptions& options) {
  const auto f = testing::panning_jpeg(3, options);
  JpegHeader h;
  CoefficientPlanes oracle;
  ASSERT_TRUE(jpeg::read_coefficients(f.data(), f.size(), oracle));
  constexpr std::size_t kChunk = 1000;
  const std::size_t chunks = (f.size() + kChunk - 1) / kChunk;
  std::vector<ResyncPoint> points(chunks);
  const ResyncIndexResult r =
      build_resync_index(f.data(), f.size(), kChunk, h, points.data(), chunks);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.mcus, h.mcu_count);
  EXPECT_EQ(points[0].mcu, 0);  // the header is ~600 bytes: the scan starts in chunk 0
  std::uint32_t checked = 0;
  for (std::size_t i = 0; i < chunks; ++i) {
    if (points[i].mcu == kNoResyncMcu) {
      // Only a last chunk holding nothing but the end of the final MCU and the EOI may have none.
      EXPECT_EQ(i, chunks - 1);
      EXPECT_LT(f.size() - i * kChunk, 64u);
      continue;
    }
    if (i > 0) {
      EXPECT_GT(points[i].mcu, points[i - 1].mcu);
    }
    // Only this chunk's bytes are available: decode from its point until they run out.
    const std::size_t end = std::min(f.size(), (i + 1) * kChunk);
    ScanDecoder d(h, f.data(), end);
    d.seek({static_cast<std::uint32_t>(i * kChunk + points[i].bit_offset / 8u),
            static_cast<std::uint8_t>(points[i].bit_offset % 8u)},
           points[i].mcu, points[i].dc);
    CoefficientBlock blocks[kMaxBlocksPerMcu];
    for (;;) {
      const std::uint32_t m = d.next_mcu();
      if (d.decode_mcu(blocks) != McuStatus::kOk) break;
      const int bx = static_cast<int>(m % h.mcus_x) * 2, by = static_cast<int>(m / h.mcus_x);
      ASSERT_EQ(std::memcmp(blocks[0], oracle.block(0, bx, by), 128), 0) << "mcu " << m;
      ASSERT_EQ(std::memcmp(blocks[1], oracle.block(0, bx + 1, by), 128), 0) << "mcu " << m;
      ASSERT_EQ(std::memcmp(blocks[2], oracle.block(1, bx / 2, by), 128), 0) << "mcu " << m;
      ASSERT_EQ(std::memcmp(blocks[3], oracle.block(2, bx / 2, by), 128), 0) << "mcu " << m;
      ++checked;
    }
    if (i + 1 < chunks && points[i + 1].mcu != kNoResyncMcu) {
      EXPECT_GE(d.next_mcu() + 1, points[i + 1].mcu) << "chunk " << i;
    }
  }
  // Every MCU but those straddling a chunk boundary decodes from its own chunk.
  EXPECT_GE(checked, h.mcu_count - chunks);
}

TEST(ResyncIndex, RestartIntervalsResetThePredictors) {
  jpeg::EncodeOptions o;
  o.restart_interval = 40;
  const auto f = testing::panning_jpeg(3, o);
  JpegHeader h;
  std::vector<ResyncPoint> points((f.size() + 499) / 500);
  const ResyncIndexResult r =
      build_resync_index(f.data(), f.size(), 500, h, points.data(), points.size());
  ASSERT_TRUE(r.ok());
  for (const ResyncPoint& p : points) {
    if (p.mcu % 40 == 0) {
      EXPECT_EQ(p.dc[0], 0);
      EXPECT_EQ(p.dc[1], 0);
    }
  }
}

TEST(ScanDecoder, CorruptAndTruncatedScansEndCleanly) {
  const auto f = testing::panning_jpeg(1);
  JpegHeader h;
  ASSERT_EQ(parse_jpeg_header(f.data(), f.size(), h), JpegError::kOk);
  std::uint32_t seed = 12345;
  CoefficientBlock blocks[kMaxBlocksPerMcu];
  for (int trial = 0; trial < 200; ++trial) {
    auto g = f;
    for (int k = 0; k < 8; ++k) {
      seed = seed * 1664525u + 1013904223u;
      const std::size_t at = h.scan_offset + seed % (g.size() - h.scan_offset);
      g[at] = static_cast<std::uint8_t>(seed >> 24);
    }
    const std::size_t end = h.scan_offset + (seed >> 8) % (g.size() - h.scan_offset);
    ScanDecoder d(h, g.data(), end);
    d.seek_to_scan_start();
    McuStatus s;
    std::uint32_t n = 0;
    while ((s = d.decode_mcu(blocks)) == McuStatus::kOk) ++n;
    EXPECT_LE(n, h.mcu_count);
    EXPECT_LE(d.position().byte, end);
  }
}

}  // namespace
}  // namespace swiftlet::video
