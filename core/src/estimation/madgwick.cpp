#include "swiftlet/estimation/madgwick.h"

#include "swiftlet/estimation/initial_attitude.h"
#include "swiftlet/math/reciprocal.h"

namespace swiftlet {

namespace {

// The report's earth frame (north-west-up) -> NED: 180 deg about x. Multiplying by it only
// permutes and negates components, so the conversion is exact.
constexpr Quaternion kNwuToNed{0.0f, 1.0f, 0.0f, 0.0f};

// grad(f) = J_g^T f_g for the gravity reference (0, 0, 1) (up) and the unit accelerometer
// reading g (report eqs. 25-26 with d = [0 0 0 1]).
Quaternion gravity_gradient(const Quaternion& q, const Vec3& g) {
  const float f1 = 2.0f * (q.x * q.z - q.w * q.y) - g.x;
  const float f2 = 2.0f * (q.w * q.x + q.y * q.z) - g.y;
  const float f3 = 1.0f - 2.0f * (q.x * q.x + q.y * q.y) - g.z;
  return {-2.0f * q.y * f1 + 2.0f * q.x * f2, 2.0f * q.z * f1 + 2.0f * q.w * f2 - 4.0f * q.x * f3,
          -2.0f * q.w * f1 + 2.0f * q.z * f2 - 4.0f * q.y * f3, 2.0f * q.x * f1 + 2.0f * q.y * f2};
}

// grad(f) = J_b^T f_b for the magnetic reference (bx, 0, bz) and the unit observation m
// (report eq. 29-30).
Quaternion magnetic_gradient(const Quaternion& q, float bx, float bz, const Vec3& m) {
  const float q0 = q.w, q1 = q.x, q2 = q.y, q3 = q.z;
  const float f1 = 2.0f * bx * (0.5f - q2 * q2 - q3 * q3) + 2.0f * bz * (q1 * q3 - q0 * q2) - m.x;
  const float f2 = 2.0f * bx * (q1 * q2 - q0 * q3) + 2.0f * bz * (q0 * q1 + q2 * q3) - m.y;
  const float f3 = 2.0f * bx * (q0 * q2 + q1 * q3) + 2.0f * bz * (0.5f - q1 * q1 - q2 * q2) - m.z;
  return {-2.0f * bz * q2 * f1 + (-2.0f * bx * q3 + 2.0f * bz * q1) * f2 + 2.0f * bx * q2 * f3,
          2.0f * bz * q3 * f1 + (2.0f * bx * q2 + 2.0f * bz * q0) * f2 +
              (2.0f * bx * q3 - 4.0f * bz * q1) * f3,
          (-4.0f * bx * q2 - 2.0f * bz * q0) * f1 + (2.0f * bx * q1 + 2.0f * bz * q3) * f2 +
              (2.0f * bx * q0 - 4.0f * bz * q2) * f3,
          (-4.0f * bx * q3 + 2.0f * bz * q1) * f1 + (-2.0f * bx * q0 + 2.0f * bz * q2) * f2 +
              2.0f * bx * q1 * f3};
}

}  // namespace

void Madgwick::set_attitude(const Quaternion& body_to_ned) {
  q_ = conjugate(kNwuToNed) * normalized(body_to_ned);
  initialised_ = true;
}

Quaternion Madgwick::attitude() const { return kNwuToNed * q_; }

void Madgwick::reset() {
  q_ = Quaternion::identity();
  initialised_ = false;
}

void Madgwick::update(const ImuSample& sample, float dt_s) {
  const bool have_accel = norm_squared(sample.accel_m_s2) > 0.0f;
  const bool use_mag = s_.use_magnetometer && sample.has_mag && norm_squared(sample.mag_ut) > 0.0f;
  if (!initialised_) {
    if (!have_accel) return;  // nothing to start from yet
    set_attitude(initial_attitude(sample.accel_m_s2, sample.mag_ut, use_mag));
    return;
  }

  const Vec3& w = sample.gyro_rad_s;
  Quaternion q_dot = (q_ * Quaternion{0.0f, w.x, w.y, w.z}) * 0.5f;

  if (have_accel) {
    const Vec3 g = normalized(sample.accel_m_s2);  // reads "up" at rest, as the report's a
    Quaternion grad = gravity_gradient(q_, g);
    if (use_mag) {
      const Vec3 m = normalized(sample.mag_ut);
      const Vec3 h = rotate(q_, m);  // field in the earth frame
      float bx = square_root(h.x * h.x + h.y * h.y);
      float bz = h.z;
      if (s_.mag_reference == MadgwickMagReference::kCCode) {
        bx *= 0.5f;
        bz *= 0.5f;
      }
      grad = grad + magnetic_gradient(q_, bx, bz, m);
    }
    const float n2 = norm_squared(grad);
    if (n2 > 0.0f) q_dot = q_dot + grad * (-s_.beta * inverse_sqrt(n2));
  }
  q_ = normalized(q_ + q_dot * dt_s);
}

}  // namespace swiftlet
