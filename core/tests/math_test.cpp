#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "swiftlet/math/angle.h"
#include "swiftlet/math/euler.h"
#include "swiftlet/math/quaternion.h"
#include "swiftlet/math/vec3.h"

namespace swiftlet {
namespace {

TEST(Quaternion, HamiltonProductOfBasisElements) {
  const Quaternion i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
  EXPECT_EQ(i * j, k);                          // ij = k
  EXPECT_EQ(j * i, (Quaternion{0, 0, 0, -1}));  // ji = -k: not commutative
  EXPECT_EQ(i * i, (Quaternion{-1, 0, 0, 0}));  // i^2 = -1
}

TEST(Quaternion, RotatesBodyVectorIntoWorld) {
  // 90 deg yaw (about z down): body x (forward) points to world y (east).
  const Quaternion q = from_axis_angle({0, 0, 1}, kPi / 2);
  const Vec3 v = rotate(q, {1, 0, 0});
  EXPECT_NEAR(v.x, 0.0f, 1e-6f);
  EXPECT_NEAR(v.y, 1.0f, 1e-6f);
  EXPECT_NEAR(v.z, 0.0f, 1e-6f);
  const Vec3 back = rotate_inverse(q, v);
  EXPECT_NEAR(back.x, 1.0f, 1e-6f);
  EXPECT_NEAR(back.y, 0.0f, 1e-6f);
}

TEST(Quaternion, BodyZInWorldIsTheRotatedZAxis) {
  const Quaternion q = quaternion_from_euler({deg_to_rad(20), deg_to_rad(-35), deg_to_rad(60)});
  const Vec3 a = body_z_in_world(q), b = rotate(q, {0, 0, 1});
  EXPECT_NEAR(a.x, b.x, 1e-6f);
  EXPECT_NEAR(a.y, b.y, 1e-6f);
  EXPECT_NEAR(a.z, b.z, 1e-6f);
}

TEST(Quaternion, NormalizedHasUnitNormAndZeroBecomesIdentity) {
  const Quaternion q = normalized(Quaternion{2, 1, -1, 0.5f});
  EXPECT_NEAR(norm_squared(q), 1.0f, 1e-6f);
  EXPECT_EQ(normalized(Quaternion{0, 0, 0, 0}), Quaternion::identity());
}

TEST(Quaternion, TiltIsAngleBetweenBodyAndWorldZ) {
  EXPECT_NEAR(tilt_angle(Quaternion::identity()), 0.0f, 1e-6f);
  const Quaternion rolled = quaternion_from_euler({deg_to_rad(25), 0, deg_to_rad(70)});
  EXPECT_NEAR(rad_to_deg(tilt_angle(rolled)), 25.0f, 1e-3f);  // yaw does not tilt
  const Quaternion both = quaternion_from_euler({deg_to_rad(30), deg_to_rad(40), 0});
  // cos(tilt) = cos(roll) cos(pitch) for ZYX angles.
  EXPECT_NEAR(std::cos(tilt_angle(both)), std::cos(deg_to_rad(30)) * std::cos(deg_to_rad(40)),
              1e-5f);
}

TEST(Euler, RoundTripsOverTheWholeRange) {
  for (float roll = -170; roll <= 170; roll += 17) {
    for (float pitch = -85; pitch <= 85; pitch += 17) {
      for (float yaw = -170; yaw <= 170; yaw += 34) {
        const EulerZyx in{deg_to_rad(roll), deg_to_rad(pitch), deg_to_rad(yaw)};
        const EulerZyx out = euler_from_quaternion(quaternion_from_euler(in));
        EXPECT_NEAR(out.roll, in.roll, 2e-4f) << roll << " " << pitch << " " << yaw;
        EXPECT_NEAR(out.pitch, in.pitch, 2e-4f);
        EXPECT_NEAR(out.yaw, in.yaw, 2e-4f);
      }
    }
  }
}

TEST(Euler, ZyxSequenceMatchesComposedRotations) {
  const EulerZyx e{deg_to_rad(10), deg_to_rad(20), deg_to_rad(30)};
  const Quaternion composed = from_axis_angle({0, 0, 1}, e.yaw) *
                              from_axis_angle({0, 1, 0}, e.pitch) *
                              from_axis_angle({1, 0, 0}, e.roll);
  const Quaternion q = quaternion_from_euler(e);
  EXPECT_NEAR(q.w, composed.w, 1e-6f);
  EXPECT_NEAR(q.x, composed.x, 1e-6f);
  EXPECT_NEAR(q.y, composed.y, 1e-6f);
  EXPECT_NEAR(q.z, composed.z, 1e-6f);
}

TEST(Euler, PitchClampsAtGimbalLock) {
  // Slightly denormalised quaternion at pitch 90: the asin argument exceeds 1 without the clamp.
  const Quaternion q = quaternion_from_euler({0, kPi / 2, 0}) * 1.0001f;
  const EulerZyx e = euler_from_quaternion(q);
  EXPECT_FALSE(std::isnan(e.pitch));
  EXPECT_NEAR(e.pitch, kPi / 2, 1e-3f);
}

TEST(Angle, WrapPiStaysInHalfOpenInterval) {
  EXPECT_NEAR(wrap_pi(0.5f), 0.5f, 1e-6f);
  EXPECT_NEAR(wrap_pi(kPi + 0.5f), -kPi + 0.5f, 1e-5f);
  EXPECT_NEAR(wrap_pi(-kPi - 0.5f), kPi - 0.5f, 1e-5f);
  EXPECT_NEAR(wrap_pi(-kPi), kPi, 1e-6f);  // -pi maps to +pi
  for (float a = -1000; a < 1000; a += 0.37f) {
    const float w = wrap_pi(a);
    EXPECT_GT(w, -kPi - 1e-6f);
    EXPECT_LE(w, kPi + 1e-6f);
  }
}

TEST(Angle, Wrap180) {
  EXPECT_FLOAT_EQ(wrap_180(190.0f), -170.0f);
  EXPECT_FLOAT_EQ(wrap_180(-190.0f), 170.0f);
  EXPECT_FLOAT_EQ(wrap_180(-180.0f), 180.0f);
  EXPECT_FLOAT_EQ(wrap_180(720.0f + 45.0f), 45.0f);
}

TEST(Vec3, CrossDotNorm) {
  EXPECT_EQ(cross(Vec3{1, 0, 0}, Vec3{0, 1, 0}), (Vec3{0, 0, 1}));
  EXPECT_FLOAT_EQ(dot(Vec3{1, 2, 3}, Vec3{4, -5, 6}), 12.0f);
  EXPECT_FLOAT_EQ(norm(Vec3{3, 4, 12}), 13.0f);
  EXPECT_EQ(normalized(Vec3{}), Vec3{});
  EXPECT_NEAR(norm(normalized(Vec3{1, 1, 1})), 1.0f, 1e-6f);
}

double angle_difference(float got, double want) {
  const double e = std::fabs(static_cast<double>(got) - want);
  return e > 3.14159265358979 ? std::fabs(e - 6.28318530717959) : e;  // +pi and -pi are one
}

// The per-step Euler angles (arctangent2, and atan2 in place of asin) against what libm gives
// for the same float expressions (roll, yaw) and against pitch in double, on random attitudes
// and within 0.005 deg of +-90 deg of pitch.
TEST(Euler, FromQuaternionWithinFloatRoundingOfLibm) {
  std::mt19937 rng(5);
  std::normal_distribution<float> n(0.0f, 1.0f);
  double worst_roll_yaw = 0.0, worst_pitch = 0.0, worst_asinf = 0.0;
  for (int i = 0; i < 100000; ++i) {
    Quaternion q{n(rng), n(rng), n(rng), n(rng)};
    if (i % 10 == 0) {  // pitch 89.994 deg, up or down, any roll and yaw
      q = quaternion_from_euler({n(rng), (i % 20 == 0 ? 1.0f : -1.0f) * 1.5707f, n(rng)});
    }
    q = normalized(q);
    const EulerZyx e = euler_from_quaternion(q);
    const float r32 = 2.0f * (q.w * q.x + q.y * q.z), r33 = 1.0f - 2.0f * (q.x * q.x + q.y * q.y);
    const float r21 = 2.0f * (q.w * q.z + q.x * q.y), r11 = 1.0f - 2.0f * (q.y * q.y + q.z * q.z);
    worst_roll_yaw = std::fmax(worst_roll_yaw,
                               angle_difference(e.roll, static_cast<double>(std::atan2(r32, r33))));
    worst_roll_yaw = std::fmax(worst_roll_yaw,
                               angle_difference(e.yaw, static_cast<double>(std::atan2(r21, r11))));
    // Near +-90 deg asin is ill-conditioned (a rounding of s moves it by 1e-4 rad there), so
    // the reference is atan2(s, cos p) in double, and libm's asinf is compared below 45 deg.
    const auto w = static_cast<double>(q.w), x = static_cast<double>(q.x),
               y = static_cast<double>(q.y), z = static_cast<double>(q.z);
    const double s = 2 * (w * y - z * x);
    const double pitch = std::atan2(s, std::hypot(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)));
    worst_pitch = std::fmax(worst_pitch, angle_difference(e.pitch, pitch));
    if (std::fabs(pitch) < 0.785) {
      const float s_float = 2.0f * (q.w * q.y - q.z * q.x);
      worst_asinf = std::fmax(worst_asinf,
                              angle_difference(e.pitch, static_cast<double>(std::asin(s_float))));
    }
  }
  EXPECT_LT(worst_roll_yaw, 5e-7);  // 2 ulp at pi: each is within 1 of the truth
  EXPECT_LT(worst_pitch, 4e-7);
  // asinf also carries the quaternion's norm error (|q| = 1 +- 1e-7 scales s; atan2(s, cos p)
  // does not see a scale): measured 6.6e-7 rad.
  EXPECT_LT(worst_asinf, 1e-6);
}

}  // namespace
}  // namespace swiftlet
