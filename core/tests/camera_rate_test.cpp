// CameraRateMonitor: a camera at its rate says nothing; one that slows below 80 % is reported
// once, with the figures, and once more when it is back.
#include "swiftlet/video/camera_rate.h"

#include <string>

#include <gtest/gtest.h>

namespace swiftlet::video {
namespace {

// Feeds `seconds` of a camera at `fps` (frame count and clock continue from `frames`/`now`);
// returns the texts said.
std::vector<std::string> run(CameraRateMonitor& m, float fps, double seconds, std::uint32_t& frames,
                             std::uint32_t& now) {
  std::vector<std::string> said;
  const auto steps = static_cast<int>(seconds * 100);
  double owed = 0.0;
  for (int i = 0; i < steps; ++i) {  // the comms loop at 100 Hz
    now += 10'000;
    owed += static_cast<double>(fps) / 100.0;
    while (owed >= 1.0) {
      ++frames;
      owed -= 1.0;
    }
    char text[link::kMaxStatusText + 1] = {};
    if (m.update(frames, now, text)) said.emplace_back(text);
  }
  return said;
}

TEST(CameraRateMonitor, SaysNothingAtTheExpectedRate) {
  CameraRateMonitor m(25.0f);
  std::uint32_t frames = 0, now = 0;
  EXPECT_TRUE(run(m, 25.0f, 30.0, frames, now).empty());
  EXPECT_NEAR(m.measured_fps(), 25.0f, 0.3f);
  EXPECT_FALSE(m.slow());
}

TEST(CameraRateMonitor, ReportsASlowCameraOnceAndItsRecovery) {
  CameraRateMonitor m(25.0f);
  std::uint32_t frames = 0, now = 0xFFF0'0000u;  // across the 32-bit wrap of the clock too
  run(m, 25.0f, 6.0, frames, now);
  const auto slow = run(m, 12.0f, 20.0, frames, now);
  ASSERT_EQ(slow.size(), 1u);  // the first window that is slow (it may straddle the change)
  EXPECT_EQ(slow[0].rfind("camera: 1", 0), 0u) << slow[0];
  EXPECT_NE(slow[0].find(" FPS, fewer than the 25.0 expected"), std::string::npos) << slow[0];
  EXPECT_NEAR(m.measured_fps(), 12.0f, 0.3f);
  EXPECT_TRUE(m.slow());
  // 21 FPS is above 80 % but below the 90 % needed to call it recovered: still slow, no text.
  EXPECT_TRUE(run(m, 21.0f, 12.0, frames, now).empty());
  EXPECT_TRUE(m.slow());
  const auto back = run(m, 25.0f, 12.0, frames, now);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_NE(back[0].find(" FPS, back to the 25.0 expected"), std::string::npos) << back[0];
  EXPECT_FALSE(m.slow());
}

TEST(CameraRateMonitor, TheTextsWordsAndFigures) {
  CameraRateMonitor m(25.0f);
  char text[link::kMaxStatusText + 1] = {};
  EXPECT_FALSE(m.update(1, 1000, text));        // the first frame starts the window
  EXPECT_FALSE(m.update(40, 4'000'000, text));  // not a whole window yet
  ASSERT_TRUE(m.update(61, 5'001'000, text));   // 60 frames in 5 s
  EXPECT_STREQ(
      text,
      "camera: 12.0 FPS, fewer than the 25.0 expected (exposure, sensor clock or PSRAM bus?)");
  ASSERT_TRUE(m.update(61 + 125, 10'001'000, text));  // 125 in 5 s
  EXPECT_STREQ(text, "camera: 25.0 FPS, back to the 25.0 expected");
}

TEST(CameraRateMonitor, ACameraThatStartsLateIsNotSlow) {
  CameraRateMonitor m(25.0f);
  std::uint32_t frames = 0, now = 0;
  EXPECT_TRUE(run(m, 0.0f, 8.0, frames, now).empty());  // no frame yet: no window started
  EXPECT_TRUE(run(m, 25.0f, 20.0, frames, now).empty());
}

TEST(CameraRateMonitor, NoExpectationNoText) {
  CameraRateMonitor m(0.0f);
  std::uint32_t frames = 0, now = 0;
  EXPECT_TRUE(run(m, 3.0f, 20.0, frames, now).empty());
}

}  // namespace
}  // namespace swiftlet::video
