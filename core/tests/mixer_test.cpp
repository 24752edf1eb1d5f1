#include "swiftlet/control/mixer.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

namespace swiftlet {
namespace {

Mixer mixer(MixerGeometry g = MixerGeometry::kQuadX, float idle = 0.05f, bool air_mode = true) {
  Mixer m;
  m.configure({g, idle, air_mode});
  return m;
}

float spread(const MotorOutputs& o) {
  const auto [lo, hi] = std::minmax_element(o.command.begin(), o.command.end());
  return *hi - *lo;
}

struct MotorPlacement {
  float x, y;  // body FRD, arm direction
  bool ccw;
};

// Factors derived from the physical layout (r x F, propeller reaction torque), not copied
// from the table: roll = -y, pitch = +x, yaw = +1 for a CCW propeller.
void expect_factors_match_layout(MixerGeometry g, const MotorPlacement (&layout)[4]) {
  const MotorFactors* f = motor_factors(g);
  for (int m = 0; m < 4; ++m) {
    EXPECT_FLOAT_EQ(f[m].roll, -layout[m].y) << "M" << m + 1;
    EXPECT_FLOAT_EQ(f[m].pitch, layout[m].x) << "M" << m + 1;
    EXPECT_FLOAT_EQ(f[m].yaw, layout[m].ccw ? 1.0f : -1.0f) << "M" << m + 1;
  }
}

TEST(Mixer, QuadXFactorsFollowTheDiagram) {
  expect_factors_match_layout(MixerGeometry::kQuadX, {{1, 1, true},      // M1 front right CCW
                                                      {-1, 1, false},    // M2 rear right CW
                                                      {-1, -1, true},    // M3 rear left CCW
                                                      {1, -1, false}});  // M4 front left CW
}

TEST(Mixer, QuadPlusFactorsFollowTheDiagram) {
  expect_factors_match_layout(MixerGeometry::kQuadPlus, {{1, 0, true},      // M1 front
                                                         {0, 1, false},     // M2 right
                                                         {-1, 0, true},     // M3 rear
                                                         {0, -1, false}});  // M4 left
}

TEST(Mixer, TorqueCommandsDoNotChangeTheCollective) {
  for (MixerGeometry g : {MixerGeometry::kQuadX, MixerGeometry::kQuadPlus}) {
    const MotorFactors* f = motor_factors(g);
    float roll = 0, pitch = 0, yaw = 0;
    for (int m = 0; m < 4; ++m) {
      roll += f[m].roll;
      pitch += f[m].pitch;
      yaw += f[m].yaw;
    }
    EXPECT_FLOAT_EQ(roll, 0.0f);
    EXPECT_FLOAT_EQ(pitch, 0.0f);
    EXPECT_FLOAT_EQ(yaw, 0.0f);
  }
}

TEST(Mixer, ThrottleMapsStickToIdleThroughFull) {
  const Mixer m = mixer();
  for (float t : {0.0f, 0.3f, 1.0f}) {
    const MixerResult r = m.mix({t, 0, 0, 0});
    for (float c : r.motors.command) EXPECT_FLOAT_EQ(c, 0.05f + t * 0.95f);
    EXPECT_FALSE(r.saturated);
  }
}

TEST(Mixer, PositiveRollRaisesLeftMotorsAndKeepsTheAverage) {
  const MixerResult r = mixer().mix({0.5f, 0.1f, 0, 0});
  const auto& c = r.motors.command;
  EXPECT_FLOAT_EQ(c[2] - c[1], 0.2f);  // M3 rear left vs M2 rear right
  EXPECT_FLOAT_EQ(c[3] - c[0], 0.2f);  // M4 front left vs M1 front right
  EXPECT_NEAR((c[0] + c[1] + c[2] + c[3]) / 4, 0.05f + 0.5f * 0.95f, 1e-6f);
}

TEST(Mixer, PositivePitchRaisesFrontAndPositiveYawRaisesCcw) {
  const auto& p = mixer().mix({0.5f, 0, 0.1f, 0}).motors.command;
  EXPECT_GT(p[0], p[1]);  // M1 front > M2 rear
  EXPECT_GT(p[3], p[2]);
  const auto& y = mixer().mix({0.5f, 0, 0, 0.1f}).motors.command;
  EXPECT_GT(y[0], y[1]);  // M1 CCW > M2 CW
  EXPECT_GT(y[2], y[3]);
}

TEST(Mixer, AtFullThrottleTheCollectiveDropsToKeepTheDifferential) {
  const MixerResult r = mixer().mix({1.0f, 0.2f, 0, 0});
  EXPECT_NEAR(spread(r.motors), 0.4f, 1e-6f);
  EXPECT_FLOAT_EQ(*std::max_element(r.motors.command.begin(), r.motors.command.end()), 1.0f);
  EXPECT_TRUE(r.saturated);
}

TEST(Mixer, AirModeKeepsAuthorityAtZeroThrottle) {
  const MixerResult r = mixer().mix({0.0f, 0.2f, 0, 0});
  EXPECT_NEAR(spread(r.motors), 0.4f, 1e-6f);
  EXPECT_FLOAT_EQ(*std::min_element(r.motors.command.begin(), r.motors.command.end()), 0.05f);
  EXPECT_FALSE(r.saturated);  // delivered in full
}

TEST(Mixer, WithoutAirModeLowThrottleLosesAuthorityAndSaysSo) {
  const MixerResult r = mixer(MixerGeometry::kQuadX, 0.05f, false).mix({0.0f, 0.2f, 0, 0});
  EXPECT_LT(spread(r.motors), 0.4f);
  EXPECT_TRUE(r.saturated);
}

TEST(Mixer, RollPitchBeyondRangeScaleTogether) {
  const MixerResult r = mixer().mix({0.5f, 1.0f, 0.5f, 0});
  // rp spread 2*(1 + 0.5) = 3 > 0.95: scale 0.95 / 3, the roll:pitch ratio kept.
  EXPECT_NEAR(r.attitude_scale, 0.95f / 3.0f, 1e-6f);
  EXPECT_NEAR(spread(r.motors), 0.95f, 1e-5f);
  EXPECT_TRUE(r.saturated);
}

TEST(Mixer, YawHasLowestPriority) {
  const MixerResult r = mixer().mix({0.5f, 0.4f, 0, 0.5f});
  // Roll alone spreads 0.8 of the 0.95 range; yaw gets the remaining 0.15 on the pair where it
  // adds to roll (M3 rear left: +roll +yaw; M2 rear right: -roll -yaw): 0.8 + 2*0.5*k = 0.95.
  EXPECT_FLOAT_EQ(r.attitude_scale, 1.0f);
  EXPECT_NEAR(r.yaw_scale, 0.15f, 1e-5f);
  EXPECT_NEAR(spread(r.motors), 0.95f, 1e-5f);
}

TEST(Mixer, OutputsStayInRangeForAnyInput) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  for (MixerGeometry g : {MixerGeometry::kQuadX, MixerGeometry::kQuadPlus}) {
    const Mixer m = mixer(g, 0.08f);
    for (int i = 0; i < 20000; ++i) {
      const MixerResult r = m.mix({u(rng), u(rng), u(rng), u(rng)});
      for (float c : r.motors.command) {
        ASSERT_GE(c, 0.08f);
        ASSERT_LE(c, 1.0f);
      }
      ASSERT_LE(spread(r.motors), 0.92f + 1e-5f);
    }
  }
}

// The desaturation as it was before the mixer lost its divides (every motor pair's margin over
// its closing rate, 17 divides at -O3): the new one must agree to float rounding.
struct PairwiseScales {
  float attitude = 1.0f;
  float yaw = 1.0f;
};
PairwiseScales pairwise_scales(const MotorFactors* f, float range, const MixerInput& in) {
  PairwiseScales k;
  float lo = 1e30f, hi = -1e30f;
  for (int m = 0; m < 4; ++m) {
    const float v = f[m].roll * in.roll + f[m].pitch * in.pitch;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (hi - lo > range) k.attitude = range / (hi - lo);
  float a[4];
  for (int m = 0; m < 4; ++m) {
    a[m] = f[m].roll * (in.roll * k.attitude) + f[m].pitch * (in.pitch * k.attitude);
  }
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const float closing = (f[i].yaw - f[j].yaw) * in.yaw;
      const float margin = range - (a[i] - a[j]);
      // closing > 0: the old code lacked it, so a same-rotation pair left a hair over range by
      // step 1's rounding gave -4.8e-8 / 0 = -inf and cut yaw to nothing.
      if (closing > 0.0f && closing > margin) {
        k.yaw = std::min(k.yaw, std::max(0.0f, margin / closing));
      }
    }
  }
  return k;
}

TEST(Mixer, AgreesWithThePairwiseDivisionToFloatRounding) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  int cut_attitude = 0, cut_yaw = 0;
  for (MixerGeometry g : {MixerGeometry::kQuadX, MixerGeometry::kQuadPlus}) {
    const Mixer m = mixer(g, 0.05f);
    for (int i = 0; i < 50000; ++i) {
      const MixerInput in{0.5f, u(rng), u(rng), u(rng)};
      const MixerResult r = m.mix(in);
      const PairwiseScales want = pairwise_scales(motor_factors(g), 0.95f, in);
      ASSERT_NEAR(r.attitude_scale, want.attitude, 3e-7f * want.attitude) << i;  // 2.5 ulp
      // The yaw delivered; the scale itself is ill-conditioned when |yaw| is tiny.
      ASSERT_NEAR(in.yaw * r.yaw_scale, in.yaw * want.yaw, 1e-6f) << i;
      cut_attitude += want.attitude < 1.0f;
      cut_yaw += want.yaw < 1.0f;
    }
  }
  EXPECT_GT(cut_attitude, 10000);  // both cuts are exercised, not only the easy path
  EXPECT_GT(cut_yaw, 10000);
}

}  // namespace
}  // namespace swiftlet
