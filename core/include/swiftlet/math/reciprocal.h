// 1/x and 1/sqrt(x) from multiplies and adds only.
//
// The ESP32-S3's FPU multiplies and adds in one instruction each but has no divide or square
// root: a float `/` is a ~29-instruction library call and `sqrtf` ~46. These take an estimate
// from the float's bit pattern (its exponent halved or negated) and refine it by Newton's
// method, which doubles the correct bits per step, so three steps reach float precision:
// 9 (1/x) or 13 (1/sqrt x) multiplies and subtractions, the same result on every target (with
// -ffp-contract=off each one is a correctly rounded IEEE operation).
//
// Domain: 1e-37 <= x <= 1e37 (beyond it the seed leaves the normal range). Callers test for
// zero first; the flight core takes these only of squared norms and widths it has checked.
// Measured over every float of one period of the error (a binade for 1/x, two for 1/sqrt x,
// which bounds the whole domain): relative error at most 1.483e-7 and 1.476e-7 against double
// (a correctly rounded result would be within 6e-8; core/tests/reciprocal_test.cpp).
#pragma once

#include <bit>
#include <cstdint>

namespace swiftlet {

inline constexpr float kReciprocalMin = 1e-37f;  // the domain's lower end (above)

// 1/x to float precision: the seed 0x7EF311C3 - bits(x), then three steps of y <- y (2 - x y)
// (after two the error is still 7e-6).
constexpr float reciprocal(float x) {
  float y = std::bit_cast<float>(std::uint32_t{0x7EF311C3u} - std::bit_cast<std::uint32_t>(x));
  y = y * (2.0f - x * y);
  y = y * (2.0f - x * y);
  y = y * (2.0f - x * y);
  return y;
}

// 1/sqrt(x) to float precision: the seed 0x5F375A86 - bits(x)/2 (C. Lomont, "Fast Inverse
// Square Root", 2003; within 0.18 %), then three steps of y <- y (1.5 - x/2 y^2) (after two
// the error is still 5e-6).
constexpr float inverse_sqrt(float x) {
  const float half_x = 0.5f * x;
  float y =
      std::bit_cast<float>(std::uint32_t{0x5F375A86u} - (std::bit_cast<std::uint32_t>(x) >> 1u));
  y = y * (1.5f - half_x * y * y);
  y = y * (1.5f - half_x * y * y);
  y = y * (1.5f - half_x * y * y);
  return y;
}

// sqrt(x) as x / sqrt(x), from inverse_sqrt: no square root; 0 for x <= 0 (a zero length).
constexpr float square_root(float x) { return x > 0.0f ? x * inverse_sqrt(x) : 0.0f; }

}  // namespace swiftlet
