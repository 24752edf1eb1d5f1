// The telemetry JSON the page and `swiftlet link status --json` read: the controller's terms
// per axis, each under its own name (a swapped pair in the field table would fail here).
#include "swiftlet/ground/telemetry_json.h"

#include <gtest/gtest.h>

namespace swiftlet::ground {
namespace {

TEST(TelemetryJson, EveryControllerTermIsNamedPerAxis) {
  link::TelemetryMessage t;
  for (int a = 0; a < 3; ++a) {
    AxisTerms& x = t.flight.axes[a];
    const float base = 100.0f * static_cast<float>(a + 1);
    x.angle_p = base + 1;
    x.angle_i = base + 2;
    x.angle_d = base + 3;
    x.angle_brake = base + 4;
    x.selective_factor = base + 5;
    x.p = base + 6;
    x.i = base + 7;
    x.d = base + 8;
    x.ff = base + 9;
    x.brake = base + 10;
    x.output = base + 11;
  }
  const nlohmann::json j = telemetry_to_json(t);
  ASSERT_TRUE(j.contains("pid"));
  ASSERT_EQ(j["pid"].size(), 3u);
  const char* names[] = {"angle_p", "angle_i", "angle_d", "angle_brake", "selective", "p",
                         "i",       "d",       "ff",      "brake",       "torque"};
  for (int a = 0; a < 3; ++a) {
    const nlohmann::json& axis = j["pid"][static_cast<std::size_t>(a)];
    EXPECT_EQ(axis.size(), 11u);
    for (int k = 0; k < 11; ++k) {
      EXPECT_EQ(axis.value(names[k], -1.0f),
                100.0f * static_cast<float>(a + 1) + static_cast<float>(k + 1))
          << "axis " << a << " " << names[k];
    }
  }
}

}  // namespace
}  // namespace swiftlet::ground
