// Parameter names on MAVLink: every name of the drone's table fits 16 characters, no two meet,
// short names are untouched, and long ones stay readable.
#include "swiftlet/mavlink/param_names.h"

#include <map>

#include <gtest/gtest.h>

#include "swiftlet/params/parameters.h"

namespace swiftlet::mavlink {
namespace {

TEST(MavlinkParamNames, ShortNamesAreSentAsTheyAre) {
  EXPECT_EQ(to_mavlink_name("rate.roll.kp"), "rate.roll.kp");
  EXPECT_EQ(to_mavlink_name("arm.max_throttle"), "arm.max_throttle");  // exactly 16
}

TEST(MavlinkParamNames, LongNamesLoseVowelsFromTheLastWordBack) {
  EXPECT_EQ(to_mavlink_name("ctl.angle_rate_limit"), "ctl.angle_rt_lmt");
  EXPECT_EQ(to_mavlink_name("brake.pulse_ticks"), "brake.pulse_tcks");
}

TEST(MavlinkParamNames, EveryParameterFitsAndNoTwoMeet) {
  std::map<std::string, std::string> seen;
  for (int i = 0; i < kParamCount; ++i) {
    const std::string name = param_def(i).name;
    const std::string m = to_mavlink_name(name);
    ASSERT_FALSE(m.empty()) << name << " cannot be made to fit 16 characters";
    EXPECT_LE(m.size(), kParamIdLength) << name;
    const auto [it, fresh] = seen.emplace(m, name);
    EXPECT_TRUE(fresh) << name << " and " << it->second << " are both " << m << " on MAVLink";
  }
}

}  // namespace
}  // namespace swiftlet::mavlink
