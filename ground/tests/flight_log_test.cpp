#include "swiftlet/ground/flight_log.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace swiftlet::ground {
namespace {

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string c; std::getline(s, c, ',');) out.push_back(c);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

TEST(FlightLog, EveryRowHasTheHeadersColumnsAndNoPlaceholders) {
  link::TelemetryMessage t;
  t.flight.tick = 4242;
  t.flight.state = FlightState::kArmed;
  t.flight.throttle = 0.3f;  // as a float 0.30000001: written as 0.3
  t.port.battery_v = 3.87f;
  t.port.height_m = std::numeric_limits<float>::quiet_NaN();  // no height sensor
  t.link.command_age_ms = 0xFFFF;                             // no command yet
  const auto header = cells(flight_log_header());
  const auto row = cells(flight_log_row(1.25, t));
  ASSERT_EQ(row.size(), header.size());
  auto at = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return row[i];
    }
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  EXPECT_EQ(header.front(), "time_s");
  EXPECT_EQ(at("time_s"), "1.250");
  EXPECT_EQ(at("tick"), "4242");
  EXPECT_EQ(at("state"), "ARMED");
  EXPECT_EQ(at("throttle"), "0.3");
  EXPECT_EQ(at("battery_v"), "3.87");
  EXPECT_EQ(at("height_m"), "");        // not a number standing for "none"
  EXPECT_EQ(at("command_age_ms"), "");  // not 65535
  t.port.height_m = 1.5f;
  t.link.command_age_ms = 12;
  const auto flying = cells(flight_log_row(2.0, t));
  EXPECT_EQ(flying[18 + 2], "1.5");  // height_m is the 21st column
  EXPECT_EQ(flying[26], "12");       // command_age_ms, the last before the controller's terms
}

TEST(FlightLog, TheControllersTermsHaveAColumnEach) {
  link::TelemetryMessage t;
  t.flight.axes[0].angle_brake = -1.5f;
  t.flight.axes[0].selective_factor = 0.25f;
  t.flight.axes[1].i = 0.0125f;
  t.flight.axes[2].output = -0.5f;
  const auto header = cells(flight_log_header());
  const auto row = cells(flight_log_row(0.0, t));
  ASSERT_EQ(row.size(), header.size());
  EXPECT_EQ(header.size(), 27u + 3u * 11u);
  auto at = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return row[i];
    }
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  EXPECT_EQ(at("roll_angle_brake"), "-1.5");
  EXPECT_EQ(at("roll_selective"), "0.25");
  EXPECT_EQ(at("pitch_i"), "0.0125");
  EXPECT_EQ(at("yaw_torque"), "-0.5");
  EXPECT_EQ(at("roll_torque"), "0");
  EXPECT_EQ(header.back(), "yaw_torque");
}

}  // namespace
}  // namespace swiftlet::ground
