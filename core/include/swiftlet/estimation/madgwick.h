// Madgwick's gradient-descent orientation filter, 6-axis (IMU) and 9-axis (MARG), per
// S. Madgwick, "An efficient orientation filter for inertial and inertial/magnetic sensor
// arrays", internal report, University of Bristol, 2010 (eqs. 11-14 IMU, 25-32 MARG):
//
//   q_dot = 1/2 q (x) [0, w] - beta * grad(f) / |grad(f)|,  grad(f) = J^T f
//
// one normalised gradient step per sample, integrated with the sample's dt, then normalised.
//
// Frames: body FRD, world NED. The report's filter is written for an earth frame with z up and
// the accelerometer reading +g up; fed the *negated* specific force, its equations with the
// reference (0, 0, 1) describe an earth frame with z down, which makes the filter exactly the
// report's, rotated into NED (the step is equivariant under a fixed rotation of the earth frame).
//
// Magnetic reference: we follow the report's equations, b = [0, sqrt(hx^2 + hy^2), 0, hz]
// with h = q m q*. The widely copied C code (MadgwickAHRS.c) names sqrt(hx^2 + hy^2) "2bx"
// and so works with half the reference (b/2) in f_b and J_b (dlaidig/broad issue #1,
// RideBeeline/madgwick-investigation). kOriginalCode reproduces that variant, for comparing
// with figures published with it; the default is the report's.
//
// Square roots: exact 1/sqrtf, never the bit-level "fast inverse square root", whose results
// differ between 64-bit hosts and 32-bit targets.
#pragma once

#include <cstdint>

#include "swiftlet/estimation/attitude_estimator.h"

namespace swiftlet {

enum class MadgwickMagReference : std::uint8_t {
  kAsPublished = 0,   // the report's b
  kOriginalCode = 1,  // b / 2, as MadgwickAHRS.c computes it
};

struct MadgwickSettings {
  float beta = 0.1f;  // rad/s: sqrt(3/4) * expected gyro error (report eq. 33)
  bool use_magnetometer = false;
  MadgwickMagReference mag_reference = MadgwickMagReference::kAsPublished;
};

class Madgwick final : public AttitudeEstimator {
 public:
  explicit Madgwick(const MadgwickSettings& s = {}) : s_(s) {}

  void configure(const MadgwickSettings& s) { s_ = s; }
  const MadgwickSettings& settings() const { return s_; }

  // Starts from a given attitude instead of the first sample's (reproducing other tools' runs).
  void set_attitude(const Quaternion& q) {
    q_ = normalized(q);
    initialised_ = true;
  }

  void reset() override;
  void update(const ImuSample& sample, float dt_s) override;
  Quaternion attitude() const override { return q_; }
  bool ready() const override { return initialised_; }

 private:
  MadgwickSettings s_;
  Quaternion q_;
  bool initialised_ = false;
};

}  // namespace swiftlet
