#include "swiftlet/math/reciprocal.h"

#include <bit>
#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "swiftlet/math/arctangent.h"
#include "swiftlet/math/scalar.h"

namespace swiftlet {
namespace {

// The error pattern repeats every binade (1/x) or every two (1/sqrt x): scaling x by 2 or 4
// shifts the seed's exponent and nothing else, and every Newton step then scales exactly. So
// one period, every float of it, bounds the error everywhere in the domain.
constexpr double kBound = 1.5e-7;  // measured maxima: 1.483e-7 (1/x), 1.476e-7 (1/sqrt x)

TEST(Reciprocal, EveryFloatOfOneBinadeIsWithinBound) {
  double worst = 0.0;
  const std::uint32_t end = std::bit_cast<std::uint32_t>(2.0f);
  for (std::uint32_t b = std::bit_cast<std::uint32_t>(1.0f); b < end; ++b) {
    const float x = std::bit_cast<float>(b);
    worst = std::fmax(worst,
                      std::fabs(static_cast<double>(reciprocal(x)) * static_cast<double>(x) - 1.0));
  }
  EXPECT_LT(worst, kBound);
  EXPECT_GT(worst, 5e-8);  // not correctly rounded: the bound is the real figure, not slack
}

TEST(InverseSqrt, EveryFloatOfTwoBinadesIsWithinBound) {
  double worst = 0.0;
  const std::uint32_t end = std::bit_cast<std::uint32_t>(4.0f);
  for (std::uint32_t b = std::bit_cast<std::uint32_t>(1.0f); b < end; ++b) {
    const float x = std::bit_cast<float>(b);
    const double err = static_cast<double>(inverse_sqrt(x)) * std::sqrt(static_cast<double>(x));
    worst = std::fmax(worst, std::fabs(err - 1.0));
  }
  EXPECT_LT(worst, kBound);
}

TEST(Reciprocal, HoldsAcrossTheDocumentedDomain) {
  for (const float x : {1e-37f, 3e-20f, 1e-3f, 0.51f, 7.0f, 4.5e12f, 1e37f}) {
    const auto xd = static_cast<double>(x);
    EXPECT_LT(std::fabs(static_cast<double>(reciprocal(x)) * xd - 1.0), kBound) << x;
    EXPECT_LT(std::fabs(static_cast<double>(inverse_sqrt(x)) * std::sqrt(xd) - 1.0), kBound) << x;
  }
  EXPECT_FLOAT_EQ(reciprocal(4.0f), 0.25f);
  EXPECT_FLOAT_EQ(inverse_sqrt(4.0f), 0.5f);
}

TEST(InverseSqrt, SquareRootIsXTimesIt) {
  EXPECT_FLOAT_EQ(square_root(4.0f), 2.0f);
  EXPECT_EQ(square_root(0.0f), 0.0f);
  EXPECT_EQ(square_root(-1.0f), 0.0f);  // no direction, no length: never NaN
  for (const float x : {1e-30f, 0.25f, 3.0f, 96.2f, 1e30f}) {
    const auto want = std::sqrt(static_cast<double>(x));
    EXPECT_LT(std::fabs(static_cast<double>(square_root(x)) / want - 1.0), 2e-7) << x;
  }
}

TEST(Reciprocal, QuotientOfFloatAndFixed) {
  EXPECT_NEAR(quotient_of(50.0f, 61.0f), 50.0 / 61.0, 1e-7);
  // Fixed-point keeps its exact integer divide.
  EXPECT_EQ(quotient_of(Q16(50.0f), Q16(61.0f)).raw(), (Q16(50.0f) / Q16(61.0f)).raw());
}

double angle_error(float got, double want) {
  double e = std::fabs(static_cast<double>(got) - want);
  return e > 3.14159265358979 ? std::fabs(e - 6.28318530717959) : e;  // +pi and -pi are one
}

TEST(Arctangent2, WithinBoundOnEveryDirectionAndScale) {
  double worst = 0.0;
  for (int i = 0; i < 4000; ++i) {
    const double a = -3.14159265358979 + 6.28318530717959 * i / 4000.0;
    for (int j = 0; j < 100; ++j) {
      const double r = std::exp2(-30.0 + 0.6 * j);
      const auto y = static_cast<float>(r * std::sin(a));
      const auto x = static_cast<float>(r * std::cos(a));
      worst = std::fmax(worst, angle_error(arctangent2(y, x), std::atan2(static_cast<double>(y),
                                                                         static_cast<double>(x))));
    }
  }
  EXPECT_LT(worst, 3.1e-7);  // measured 2.97e-7, near +-pi (libm's atan2f: 2.26e-7 there)
}

TEST(Arctangent2, AxesQuadrantsAndTheOrigin) {
  EXPECT_EQ(arctangent2(0.0f, 1.0f), 0.0f);
  EXPECT_FLOAT_EQ(arctangent2(1.0f, 0.0f), 1.57079633f);
  EXPECT_FLOAT_EQ(arctangent2(0.0f, -1.0f), 3.14159265f);
  EXPECT_FLOAT_EQ(arctangent2(-1.0f, 0.0f), -1.57079633f);
  EXPECT_FLOAT_EQ(arctangent2(1.0f, 1.0f), 0.785398163f);
  EXPECT_FLOAT_EQ(arctangent2(-1.0f, -1.0f), -2.35619449f);
  EXPECT_EQ(arctangent2(0.0f, 0.0f), 0.0f);
  EXPECT_EQ(arctangent2(1e-38f, -1e-38f), 0.0f);  // closer than 1e-37: no direction
  EXPECT_TRUE(std::isnan(arctangent2(std::nanf(""), 1.0f)));
  EXPECT_TRUE(std::isnan(arctangent2(1.0f, std::nanf(""))));
}

}  // namespace
}  // namespace swiftlet
