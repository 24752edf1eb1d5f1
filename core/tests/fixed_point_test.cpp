#include "swiftlet/math/fixed_point.h"

#include <limits>

#include <gtest/gtest.h>

#include "swiftlet/math/scalar.h"

namespace swiftlet {
namespace {

TEST(Fixed, ConvertsAndRoundsToNearest) {
  EXPECT_EQ(Q16(1.0f).raw(), 65536);
  EXPECT_EQ(Q16(-2.5f).raw(), -163840);
  EXPECT_EQ(Q16(1.0f / 65536.0f * 0.6f).raw(), 1);  // 0.6 lsb rounds up
  EXPECT_EQ(Q16(-1.0f / 65536.0f * 0.6f).raw(), -1);
  EXPECT_FLOAT_EQ(Q16(3.25f).to_float(), 3.25f);
}

TEST(Fixed, ArithmeticMatchesFloatWithinOneLsb) {
  const float lsb = 1.0f / 65536.0f;
  EXPECT_NEAR((Q16(1.5f) * Q16(-2.25f)).to_float(), -3.375f, lsb);
  EXPECT_NEAR((Q16(7.0f) / Q16(3.0f)).to_float(), 7.0f / 3.0f, lsb);
  EXPECT_NEAR((Q16(100.0f) - Q16(0.001f)).to_float(), 99.999f, lsb);
}

TEST(Fixed, SaturatesInsteadOfWrapping) {
  const Q16 big(30000.0f);
  EXPECT_EQ((big + big).raw(), INT32_MAX);
  EXPECT_EQ((-big - big).raw(), INT32_MIN);
  EXPECT_EQ((big * Q16(2.0f)).raw(), INT32_MAX);
  EXPECT_EQ((big * Q16(-2.0f)).raw(), INT32_MIN);
  EXPECT_EQ((-Q16::min()).raw(), INT32_MAX);
  EXPECT_EQ(Q16(1e9f).raw(), INT32_MAX);
  EXPECT_EQ(Q16(-1e9f).raw(), INT32_MIN);
}

TEST(Fixed, DivisionByZeroAndNanAreBounded) {
  EXPECT_EQ((Q16(5.0f) / Q16(0.0f)).raw(), INT32_MAX);
  EXPECT_EQ((Q16(-5.0f) / Q16(0.0f)).raw(), INT32_MIN);
  EXPECT_EQ((Q16(0.0f) / Q16(0.0f)).raw(), 0);
  EXPECT_EQ(Q16(std::numeric_limits<float>::quiet_NaN()).raw(), 0);
  EXPECT_EQ(Q16(std::numeric_limits<float>::infinity()).raw(), INT32_MAX);
}

TEST(Fixed, ScalarHelpersWorkForBothTypes) {
  EXPECT_EQ(abs_of(Q16(-3.0f)), Q16(3.0f));
  EXPECT_EQ(sign_of(Q16(-0.1f)), Q16(-1.0f));
  EXPECT_EQ(clamp_of(Q16(9.0f), Q16(-1.0f), Q16(2.0f)), Q16(2.0f));
  EXPECT_FLOAT_EQ(abs_of(-3.0f), 3.0f);
  EXPECT_EQ(sign_int(0.0f), 0);
  EXPECT_TRUE(Q16(1.0f) < Q16(1.5f));
}

}  // namespace
}  // namespace swiftlet
