// Scalar helpers shared by float and Fixed<F>, so one controller template runs in both.
#pragma once

#include "swiftlet/math/fixed_point.h"
#include "swiftlet/math/reciprocal.h"

namespace swiftlet {

constexpr float to_float(float v) { return v; }
template <int F>
constexpr float to_float(Fixed<F> v) {
  return v.to_float();
}

template <typename T>
constexpr T abs_of(T v) {
  return v < T(0.0f) ? -v : v;
}

template <typename T>
constexpr T clamp_of(T v, T lo, T hi) {
  return v < lo ? lo : (hi < v ? hi : v);
}

template <typename T>
constexpr T min_of(T a, T b) {
  return b < a ? b : a;
}

template <typename T>
constexpr T max_of(T a, T b) {
  return a < b ? b : a;
}

// a / b for 1e-37 <= b <= 1e37 on per-step paths: a float by reciprocal() (the S3 has no divide
// instruction; within 1.5e-7 of a / b), a Fixed by its exact integer divide.
constexpr float quotient_of(float a, float b) { return a * reciprocal(b); }
template <int F>
constexpr Fixed<F> quotient_of(Fixed<F> a, Fixed<F> b) {
  return a / b;
}

// -1, 0 or +1 in the scalar's own type.
template <typename T>
constexpr T sign_of(T v) {
  return v > T(0.0f) ? T(1.0f) : (v < T(0.0f) ? T(-1.0f) : T(0.0f));
}

template <typename T>
constexpr int sign_int(T v) {
  return v > T(0.0f) ? 1 : (v < T(0.0f) ? -1 : 0);
}

}  // namespace swiftlet
