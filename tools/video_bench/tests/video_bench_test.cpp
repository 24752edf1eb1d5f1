#include "video_bench.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "loss_model.h"
#include "png_image.h"

namespace swiftlet::videobench {
namespace {

TEST(LossModel, RandomLossHitsItsRateAndRepeatsPerSeed) {
  LossModel m;
  m.loss = 0.1;
  m.seed = 4;
  const auto a = relay_order(m, 100000), b = relay_order(m, 100000);
  EXPECT_EQ(a, b);
  EXPECT_NEAR(1.0 - static_cast<double>(a.size()) / 100000.0, 0.1, 0.005);
  m.seed = 5;
  EXPECT_NE(relay_order(m, 100000), a);
}

TEST(LossModel, BurstsHaveTheirMeanLengthAndRate) {
  LossModel m;
  m.kind = LossModel::Kind::kBurst;
  m.loss = 0.05;
  m.mean_burst = 4.0;
  const auto kept = relay_order(m, 200000);
  std::size_t bursts = 0, lost = 0;
  std::size_t expected = 0;
  for (std::size_t i : kept) {
    if (i > expected) {
      ++bursts;
      lost += i - expected;
    }
    expected = i + 1;
  }
  EXPECT_NEAR(static_cast<double>(lost) / 200000.0, 0.05, 0.01);
  EXPECT_NEAR(static_cast<double>(lost) / static_cast<double>(bursts), 4.0, 0.4);
}

TEST(LossModel, ReorderingLosesNothingAndMovesPacketsAFewPlaces) {
  LossModel m;
  m.reorder = 0.05;
  const auto kept = relay_order(m, 10000);
  ASSERT_EQ(kept.size(), 10000u);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const long d = static_cast<long>(kept[i]) - static_cast<long>(i);
    EXPECT_LE(std::labs(d), 3);
    moved += d != 0 ? 1 : 0;
  }
  EXPECT_GT(moved, 200u);
}

TEST(Scoring, PsnrOfKnownDifference) {
  jpeg::Image a, b;
  a.width = b.width = 4;
  a.height = b.height = 1;
  a.rgb.assign(12, 100);
  b.rgb.assign(12, 110);  // MSE 100 -> 10 log10(65025 / 100) = 28.13 dB
  EXPECT_NEAR(psnr_rgb(a, b), 28.131, 0.001);
  EXPECT_TRUE(std::isinf(psnr_rgb(a, a)));  // uncapped
  b.width = 2;  // a missing or mis-sized picture scores as the worst, not as a good one
  b.rgb.resize(6);
  EXPECT_EQ(mse_rgb(a, b), 255.0 * 255.0);
}

// The display score averages squared error, not dB: one exact slot and one at MSE 100 score
// 10 log10(65025 / 50) = 31.14 dB (a mean of per-slot dB would be infinite, or inflated by a
// cap: (99 + 28.13) / 2 = 63.6 dB with the old 99 dB cap).
TEST(Scoring, DisplayPsnrIsThatOfTheMeanSquaredError) {
  jpeg::Image a, b;
  a.width = b.width = 4;
  a.height = b.height = 1;
  a.rgb.assign(12, 100);
  b.rgb.assign(12, 110);
  EXPECT_NEAR(psnr_from_mse(0.5 * (mse_rgb(a, a) + mse_rgb(a, b))), 31.141, 0.001);
}

TEST(VideoBench, SwiftletAtNoLossShowsEveryFrameExactly) {
  const Sequence seq = synthetic_sequence(6, 50);
  SwiftletOptions o;
  o.repeats = 1;
  const Result r = run_swiftlet(seq, LossModel{}, o);
  EXPECT_EQ(r.frames_shown, 6u);
  EXPECT_EQ(r.frames_exact, 6u);
  EXPECT_GT(r.display_psnr, 25.0);
  EXPECT_EQ(r.concealed_percent, 0.0);
  EXPECT_EQ(r.packets, r.packets_delivered);
}

TEST(VideoBench, ConcealmentBeatsHoldingTheLastFrameUnderLoss) {
  const Sequence seq = synthetic_sequence(20, 50);
  LossModel loss;
  loss.loss = 0.1;
  SwiftletOptions o;
  o.repeats = 1;
  const Result motion = run_swiftlet(seq, loss, o);
  o.resync_points = false;
  o.concealment = ground::Concealment::kPrevious;
  const Result first_gap = run_swiftlet(seq, loss, o);
  EXPECT_EQ(motion.frames_shown, 20u);
  EXPECT_GT(motion.display_psnr, first_gap.display_psnr + 2.0);
}

TEST(VideoBench, PercentilesAreNearestRank) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  const Percentiles p = percentiles(v);
  EXPECT_EQ(p.p50, 50.0);
  EXPECT_EQ(p.p95, 95.0);
  EXPECT_EQ(p.max, 100.0);
  EXPECT_EQ(percentiles({}).max, 0.0);
  EXPECT_EQ(percentiles({7.0}).p50, 7.0);
}

// Per-frame latency: the sender paces a frame's chunks over its 40 ms slot and the air adds
// 2 ms, so a complete frame is shown after its last chunk (> 40 ms after capture), and its
// first chunk arrives exactly 2 ms after capture.
TEST(VideoBench, LatencyPerFrameFollowsTheSendersPacing) {
  const Sequence seq = synthetic_sequence(12, 50);
  SwiftletOptions o;
  o.repeats = 1;
  const Result clean = run_swiftlet(seq, LossModel{}, o);
  ASSERT_TRUE(clean.latency_measured);
  EXPECT_GT(clean.capture_to_display_ms.p50, 40.0);
  EXPECT_NEAR(clean.capture_to_display_ms.p50 - clean.receive_to_display_ms.p50, 2.0, 1e-6);
  EXPECT_NEAR(clean.capture_to_display_ms.max - clean.receive_to_display_ms.max, 2.0, 1e-6);
  LossModel loss;
  loss.loss = 0.2;
  // A frame with holes waits for the next frame's first chunk (+ 6 ms) before it is shown.
  const Result lossy = run_swiftlet(seq, loss, o);
  EXPECT_GT(lossy.capture_to_display_ms.p95, clean.capture_to_display_ms.p95 + 4.0);
}

TEST(VideoBench, GstreamerPeerDropsFramesWithAnyLoss) {
  if (!gstreamer_available())
    GTEST_SKIP() << "GStreamer (gstreamer1.0-plugins-good/-bad) not installed";
  const Sequence seq = synthetic_sequence(12, 50);
  GstreamerOptions g;
  g.work_dir = ::testing::TempDir() + "/swiftlet-gst-test";
  g.measure_throughput = false;
  const Result clean = run_gstreamer(seq, LossModel{}, g);
  EXPECT_EQ(clean.frames_shown, 12u);
  LossModel loss;
  loss.loss = 0.2;
  const Result lossy = run_gstreamer(seq, loss, g);
  EXPECT_LT(lossy.frames_shown, 6u);  // (1 - 0.2)^22: almost every frame has a lost packet
  // The same work folder for another sequence: its own stream, not the cached one.
  const Sequence other = synthetic_sequence(7, 30);
  EXPECT_EQ(run_gstreamer(other, LossModel{}, g).frames_shown, 7u);
  EXPECT_EQ(run_gstreamer(seq, LossModel{}, g).frames_shown, 12u);
}

}  // namespace
}  // namespace swiftlet::videobench

namespace swiftlet::videobench {
namespace {

// PNG originals are encoded the camera's way and scored against the PNGs: the synthetic renders
// written as PNG load back as exactly the synthetic sequence (same originals, same JPEG bytes).
TEST(VideoBench, PngOriginalsAreEncodedTheCamerasWay) {
  const Sequence synthetic = synthetic_sequence(3, 40);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("swiftlet_png_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (std::size_t i = 0; i < synthetic.originals.size(); ++i) {
    std::string error;
    // Appended, not "f" + std::to_string(i): GCC 12 at -O3 warns falsely on that (-Wrestrict).
    std::string name = "f";
    name += std::to_string(i);
    name += ".png";
    ASSERT_TRUE(write_png_rgb((dir / name).string(), synthetic.originals[i], error)) << error;
  }
  const Sequence loaded = load_sequence(dir.string(), 40);
  ASSERT_EQ(loaded.jpegs.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(loaded.originals[i].rgb, synthetic.originals[i].rgb);
    EXPECT_EQ(loaded.jpegs[i], synthetic.jpegs[i]);
  }
  EXPECT_NE(loaded.name.find("PNG originals"), std::string::npos);
  // A broken file is an error that names it.
  std::ofstream(dir / "f9.png") << "not a png";
  try {
    load_sequence(dir.string(), 40);
    ADD_FAILURE() << "a broken PNG loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("f9.png"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swiftlet::videobench
