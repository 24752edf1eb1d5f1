// The Joy map: axes and buttons to pilot input; anything short, not finite or out of range is
// refused with the reason, never clamped.
#include "swiftlet/ros/joy_input.h"

#include <limits>

#include <gtest/gtest.h>

namespace swiftlet::ros_frontend {
namespace {

TEST(JoyInput, TheDocumentedMap) {
  const JoyReading r = read_joy({0.25f, -0.5f, 0.75f, 0.6f}, {1, 1}, true);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_FLOAT_EQ(r.input.roll, 0.25f);
  EXPECT_FLOAT_EQ(r.input.pitch, -0.5f);
  EXPECT_FLOAT_EQ(r.input.yaw, 0.75f);
  EXPECT_FLOAT_EQ(r.input.throttle, 0.6f);
  EXPECT_TRUE(r.input.deadman);
  EXPECT_TRUE(r.input.arm);  // from the arm service, not the message
  EXPECT_EQ(r.input.mode, FlightMode::kRate);
  const JoyReading released = read_joy({0, 0, 0, 0}, {0}, false);
  ASSERT_TRUE(released.ok());
  EXPECT_FALSE(released.input.deadman);
  EXPECT_EQ(released.input.mode, FlightMode::kAngle);  // no mode button: angle
}

TEST(JoyInput, BrokenMessagesAreRefusedWithTheReason) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const struct {
    std::vector<float> axes;
    std::vector<int> buttons;
    const char* why;
  } cases[] = {
      {{0, 0}, {1}, "4 axes"},
      {{0, 0, 0, 0.5f}, {}, "button 0"},
      {{nan, 0, 0, 0.5f}, {1}, "axis 0 (roll)"},
      {{0, 1.5f, 0, 0.5f}, {1}, "axis 1 (pitch) outside -1…1"},
      {{0, 0, 0, -0.2f}, {1}, "axis 3 (throttle) outside 0…1"},
      {{0, 0, 0, std::numeric_limits<float>::infinity()}, {1}, "axis 3"},
      {{0, 0, 0, 0.5f}, {2}, "button 0 must be 0 or 1"},
  };
  for (const auto& c : cases) {
    const JoyReading r = read_joy(c.axes, c.buttons, true);
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.error.find(c.why), std::string::npos) << r.error;
  }
}

}  // namespace
}  // namespace swiftlet::ros_frontend
