// ToyRotorPlant: rotation-only rigid body driven by the four motor commands through the mixer
// factors, for closed-loop tests of the flight core without the simulator: angular acceleration
// = authority * (factor-weighted motor sum) - damping * rate. Integrated with first-order
// quaternion kinematics and one normalisation (arithmetic and sqrt only, so it is bit-identical
// across targets). Its accelerometer reads gravity only (hovering, no translation), times
// `load_factor`, which a test raises for a few ticks to stand for a touchdown.
#pragma once

#include "swiftlet/control/mixer.h"
#include "swiftlet/hal/imu_sample.h"
#include "swiftlet/math/angle.h"
#include "swiftlet/math/quaternion.h"

namespace swiftlet::testing {

struct ToyRotorPlant {
  Quaternion attitude;
  Vec3 rate_rad_s;
  float load_factor = 1.0f;  // specific force in g
  float authority = 150.0f;  // rad/s^2 per unit of factor-weighted motor differential
  float damping = 2.0f;      // 1/s
  Vec3 disturbance;          // rad/s^2, added while non-zero

  void step(const MotorOutputs& motors, float dt) {
    const MotorFactors* f = motor_factors(MixerGeometry::kQuadX);
    Vec3 torque;
    for (int m = 0; m < kMotorCount; ++m) {
      const float c = motors.command[static_cast<unsigned>(m)];
      torque += Vec3{f[m].roll, f[m].pitch, 0.2f * f[m].yaw} * c;  // yaw authority is weaker
    }
    const Vec3 accel = torque * (0.25f * authority) - rate_rad_s * damping + disturbance;
    rate_rad_s += accel * dt;
    const Quaternion omega{0.0f, rate_rad_s.x, rate_rad_s.y, rate_rad_s.z};
    attitude = normalized(attitude + (attitude * omega) * (0.5f * dt));
  }

  ImuSample sample(std::uint64_t t_us) const {
    ImuSample s;
    s.timestamp_us = t_us;
    s.gyro_rad_s = rate_rad_s;
    s.accel_m_s2 = rotate_inverse(attitude, Vec3{0.0f, 0.0f, -kGravity * load_factor});
    s.healthy = true;
    return s;
  }
};

}  // namespace swiftlet::testing
