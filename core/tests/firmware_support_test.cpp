// The portable parts of the firmware's support code: battery monitor, status LED pattern, and
// pairing (console key line, Wi-Fi name and password).
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "swiftlet/drivers/battery_monitor.h"
#include "swiftlet/flight/status_pattern.h"
#include "swiftlet/link/pairing.h"
#include "swiftlet/testing/test_link.h"

namespace swiftlet {
namespace {

TEST(BatteryMonitor, CountsCellsAndFilters) {
  BatteryMonitor b;          // divider 2
  b.update(2100.0f, 0.01f);  // 4.2 V: a full 1S
  EXPECT_EQ(b.cells(), 1);
  EXPECT_NEAR(b.volts(), 4.2f, 1e-4f);
  EXPECT_FALSE(b.low());
  for (int i = 0; i < 10; ++i) b.update(1600.0f, 0.01f);  // 3.2 V sag for 0.1 s
  EXPECT_GT(b.volts(), 4.0f);  // a short sag is filtered (1 s time constant)
  for (int i = 0; i < 1000; ++i) b.update(1700.0f, 0.01f);  // 3.4 V for 10 s
  EXPECT_NEAR(b.volts(), 3.4f, 0.01f);
  EXPECT_TRUE(b.low());
  EXPECT_FALSE(b.critical());
  BatteryMonitor three_cell({4.0f});  // 4:1 divider
  three_cell.update(3000.0f, 0.01f);  // 12.0 V
  EXPECT_EQ(three_cell.cells(), 3);
  EXPECT_NEAR(three_cell.cell_volts(), 4.0f, 1e-3f);
}

// Low at 3.5 V per cell, critical at 3.3 V, each left only 0.1 V above its threshold.
TEST(BatteryMonitor, LevelsEnterAtOnceAndLeaveWithHysteresis) {
  BatteryMonitor b({1.0f, 0.0f});  // 1:1 divider, unfiltered: each reading is the voltage
  const auto at = [&b](float volts) {
    b.update(volts * 1000.0f, 0.01f);
    return b.level();
  };
  EXPECT_EQ(at(4.1f), BatteryLevel::kOk);
  EXPECT_EQ(b.cells(), 1);
  EXPECT_EQ(at(3.51f), BatteryLevel::kOk);
  EXPECT_EQ(at(3.49f), BatteryLevel::kLow);
  EXPECT_EQ(at(3.55f), BatteryLevel::kLow);  // back above 3.5, not above 3.6: still low
  EXPECT_TRUE(b.low());
  EXPECT_FALSE(b.critical());
  EXPECT_EQ(at(3.29f), BatteryLevel::kCritical);  // straight from low
  EXPECT_EQ(at(3.39f), BatteryLevel::kCritical);
  EXPECT_EQ(at(3.45f), BatteryLevel::kLow);  // cleared 3.3 + 0.1, not 3.5
  EXPECT_EQ(at(3.61f), BatteryLevel::kOk);
  EXPECT_EQ(at(3.2f), BatteryLevel::kCritical);  // ok straight to critical
  EXPECT_EQ(at(4.2f), BatteryLevel::kOk);        // a fresh pack: all the way back
  BatteryMonitor two_cell({1.0f, 0.0f});
  two_cell.update(8000.0f, 0.01f);
  EXPECT_EQ(two_cell.cells(), 2);
  two_cell.update(6900.0f, 0.01f);  // 3.45 V per cell
  EXPECT_EQ(two_cell.level(), BatteryLevel::kLow);
}

TEST(BatteryMonitor, NoBatteryAndBadReadings) {
  BatteryMonitor b;
  b.update(100.0f, 0.01f);  // 0.2 V: nothing plugged in
  EXPECT_FALSE(b.present());
  EXPECT_FALSE(b.low());  // no battery is not a low battery
  EXPECT_EQ(b.level(), BatteryLevel::kOk);
  b.update(NAN, 0.01f);
  b.update(-5.0f, 0.01f);
  EXPECT_FALSE(b.present());
  b.update(2000.0f, 0.01f);
  EXPECT_TRUE(b.present());
  b.update(NAN, 0.01f);
  EXPECT_NEAR(b.volts(), 4.0f, 1e-4f);
}

TEST(StatusPattern, FollowsTheState) {
  FlightTelemetry t;
  t.arm_refusal = ArmRefusal::kNoLink;
  EXPECT_EQ(status_pattern(t, true, false), StatusPattern::kNoLink);
  EXPECT_EQ(status_pattern(t, false, false), StatusPattern::kFault);
  t.arm_refusal = ArmRefusal::kThrottleNotLow;
  EXPECT_EQ(status_pattern(t, true, false), StatusPattern::kCannotArm);
  t.arm_refusal = ArmRefusal::kNone;
  EXPECT_EQ(status_pattern(t, true, false), StatusPattern::kReady);
  t.state = FlightState::kArmed;
  EXPECT_EQ(status_pattern(t, true, false), StatusPattern::kArmed);
  EXPECT_EQ(status_pattern(t, true, true), StatusPattern::kArmedLowBattery);
  t.state = FlightState::kFailsafe;
  EXPECT_EQ(status_pattern(t, true, true), StatusPattern::kFailsafe);
}

// Fraction of the time on, and the number of off->on edges, over 2 s.
std::pair<float, int> duty_and_flashes(StatusPattern p) {
  int on = 0, edges = 0;
  bool last = status_led_on(p, 1999);
  for (std::uint32_t ms = 0; ms < 2000; ++ms) {
    const bool now = status_led_on(p, ms);
    on += now ? 1 : 0;
    edges += (now && !last) ? 1 : 0;
    last = now;
  }
  return {static_cast<float>(on) / 2000.0f, edges};
}

TEST(StatusPattern, EachPatternIsDistinct) {
  EXPECT_EQ(duty_and_flashes(StatusPattern::kArmed).first, 1.0f);
  EXPECT_EQ(duty_and_flashes(StatusPattern::kFault).second, 6);      // 3 a second
  EXPECT_EQ(duty_and_flashes(StatusPattern::kFailsafe).second, 10);  // 5 Hz
  EXPECT_EQ(duty_and_flashes(StatusPattern::kNoLink).second, 1);     // 0.5 Hz
  EXPECT_EQ(duty_and_flashes(StatusPattern::kCannotArm).second, 2);  // 1 Hz, half on
  EXPECT_NEAR(duty_and_flashes(StatusPattern::kCannotArm).first, 0.5f, 1e-3f);
  EXPECT_EQ(duty_and_flashes(StatusPattern::kReady).second, 2);  // short flashes
  EXPECT_LT(duty_and_flashes(StatusPattern::kReady).first, 0.1f);
  EXPECT_GT(duty_and_flashes(StatusPattern::kArmedLowBattery).first, 0.85f);
  EXPECT_EQ(duty_and_flashes(StatusPattern::kArmedLowBattery).second, 2);
}

link::ConsoleLine parse(const std::string& s) {
  return link::parse_console_line(s.data(), s.size());
}

TEST(Pairing, ConsoleLines) {
  const std::string hex = "00112233445566778899aabbccddeeff00112233445566778899AABBCCDDEEFF";
  const link::ConsoleLine k = parse("  key " + hex + "\r\n");
  ASSERT_EQ(k.command, link::ConsoleCommand::kKey);
  EXPECT_EQ(k.key[0], 0x00);
  EXPECT_EQ(k.key[1], 0x11);
  EXPECT_EQ(k.key[15], 0xff);
  EXPECT_EQ(k.key[31], 0xff);
  EXPECT_EQ(parse("key " + hex.substr(1)).command, link::ConsoleCommand::kMalformed);  // 63 digits
  EXPECT_EQ(parse("key " + hex + "0").command, link::ConsoleCommand::kMalformed);      // 65
  EXPECT_EQ(parse("key " + hex.substr(0, 63) + "g").command, link::ConsoleCommand::kMalformed);
  EXPECT_EQ(parse("key").command, link::ConsoleCommand::kMalformed);
  EXPECT_EQ(parse("status").command, link::ConsoleCommand::kStatus);
  EXPECT_EQ(parse("reboot\r").command, link::ConsoleCommand::kReboot);
  EXPECT_EQ(parse("reboot now").command, link::ConsoleCommand::kUnknown);
  EXPECT_EQ(parse("keys " + hex).command, link::ConsoleCommand::kUnknown);
  EXPECT_EQ(parse("   ").command, link::ConsoleCommand::kNone);
}

TEST(Pairing, WifiNameAndPasswordFollowTheKey) {
  const testing::ToyMac a(1), b(2);
  char pa[17], pb[17], again[17];
  link::wifi_password(a, pa);
  link::wifi_password(b, pb);
  link::wifi_password(a, again);
  EXPECT_EQ(std::strlen(pa), 16u);
  EXPECT_STREQ(pa, again);
  EXPECT_STRNE(pa, pb);
  const std::uint8_t mac[6] = {0x34, 0x85, 0x18, 0x01, 0xab, 0x0c};
  char ssid[14];
  link::wifi_ssid(mac, ssid);
  EXPECT_STREQ(ssid, "swiftlet-ab0c");
}

}  // namespace
}  // namespace swiftlet
