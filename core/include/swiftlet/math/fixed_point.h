// Fixed<F>: a saturating signed fixed-point number, 32-bit storage with F fraction bits and
// 64-bit intermediates (Q15.16 for F = 16, range about +-32768 with 1.5e-5 resolution).
//
// Written by hand because no Debian-packaged library offers a freestanding, saturating,
// constexpr fixed-point type that builds for Xtensa and Cortex-M without libstdc++ runtime.
// Saturation (never wrap-around) matters in a controller: an overflowing D term must clip to the
// output limit, not flip sign.
#pragma once

#include <compare>
#include <cstdint>

namespace swiftlet {

template <int FracBits>
class Fixed {
  static_assert(FracBits > 0 && FracBits < 31, "fraction bits must leave a sign and integer bit");

 public:
  using Raw = std::int32_t;
  static constexpr int kFracBits = FracBits;
  static constexpr Raw kRawOne = Raw{1} << FracBits;

  constexpr Fixed() = default;
  // Implicit from float so generic code can write T(0.5f); rounds to nearest and saturates.
  constexpr Fixed(float value)
      : raw_(from_float_raw(value)) {}  // NOLINT(google-explicit-constructor)

  static constexpr Fixed from_raw(Raw raw) {
    Fixed f;
    f.raw_ = raw;
    return f;
  }
  static constexpr Fixed max() { return from_raw(INT32_MAX); }
  static constexpr Fixed min() { return from_raw(INT32_MIN); }
  static constexpr Fixed epsilon() { return from_raw(1); }

  constexpr Raw raw() const { return raw_; }
  constexpr float to_float() const { return static_cast<float>(raw_) * kInvScale; }

  constexpr Fixed operator+(Fixed o) const {
    return from_raw(saturate(std::int64_t{raw_} + std::int64_t{o.raw_}));
  }
  constexpr Fixed operator-(Fixed o) const {
    return from_raw(saturate(std::int64_t{raw_} - std::int64_t{o.raw_}));
  }
  constexpr Fixed operator-() const { return from_raw(saturate(-std::int64_t{raw_})); }
  constexpr Fixed operator*(Fixed o) const {
    const std::int64_t product = std::int64_t{raw_} * std::int64_t{o.raw_};
    // Round half up, then an arithmetic shift (defined for negative values since C++20).
    return from_raw(saturate((product + (std::int64_t{1} << (FracBits - 1))) >> FracBits));
  }
  // Division by zero saturates toward the numerator's sign (0/0 is 0): a controller must get a
  // bounded number, never a trap.
  constexpr Fixed operator/(Fixed o) const {
    if (o.raw_ == 0) return raw_ > 0 ? max() : (raw_ < 0 ? min() : Fixed{});
    const std::int64_t num = std::int64_t{raw_} * kRawOne;  // raw << F without UB on negatives
    return from_raw(saturate(num / std::int64_t{o.raw_}));
  }
  constexpr Fixed& operator+=(Fixed o) { return *this = *this + o; }
  constexpr Fixed& operator-=(Fixed o) { return *this = *this - o; }
  constexpr Fixed& operator*=(Fixed o) { return *this = *this * o; }

  constexpr bool operator==(const Fixed&) const = default;
  constexpr auto operator<=>(const Fixed&) const = default;

 private:
  static constexpr float kScale = static_cast<float>(kRawOne);
  static constexpr float kInvScale = 1.0f / kScale;

  static constexpr Raw saturate(std::int64_t v) {
    if (v > INT32_MAX) return INT32_MAX;
    if (v < INT32_MIN) return INT32_MIN;
    return static_cast<Raw>(v);
  }
  static constexpr Raw from_float_raw(float value) {
    if (!(value == value)) return 0;  // NaN carries no information: map it to zero
    const float scaled = value * kScale;
    // 2^31 as a float; compare before converting (float -> int32 overflow is undefined).
    if (scaled >= 2147483648.0f) return INT32_MAX;
    if (scaled <= -2147483648.0f) return INT32_MIN;
    const float rounded = scaled >= 0.0f ? scaled + 0.5f : scaled - 0.5f;
    return static_cast<Raw>(rounded);
  }

  Raw raw_ = 0;
};

using Q16 = Fixed<16>;

}  // namespace swiftlet
