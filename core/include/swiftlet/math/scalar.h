// Scalar helpers shared by float and Fixed<F>, so one controller template runs in both.
#pragma once

#include "swiftlet/math/fixed_point.h"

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
