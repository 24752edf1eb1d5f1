// Angle units and wrapping. Float only: the S3 FPU is single precision.
#pragma once

namespace swiftlet {

inline constexpr float kPi = 3.14159265358979f;
inline constexpr float kTwoPi = 6.28318530717959f;
inline constexpr float kDegPerRad = 57.2957795130823f;
inline constexpr float kRadPerDeg = 0.0174532925199433f;
// Standard gravity, m/s^2 (CGPM 1901; also the MPU-6000/6050 datasheet's "g").
inline constexpr float kGravity = 9.80665f;

constexpr float deg_to_rad(float deg) { return deg * kRadPerDeg; }
constexpr float rad_to_deg(float rad) { return rad * kDegPerRad; }

// Wraps to (-pi, pi]. Bounded loop-free for any finite input within +-1e6 rad.
float wrap_pi(float rad);

// Wraps to (-180, 180].
float wrap_180(float deg);

}  // namespace swiftlet
