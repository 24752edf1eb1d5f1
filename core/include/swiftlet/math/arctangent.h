// atan2 without a divide or a library call, for the per-step Euler angles.
//
// libm's atan2f divides y by x (a ~29-instruction call on the ESP32-S3, whose FPU has no
// divide) and costs ~117 instructions on x86. This one reduces to t = min/max in [0, 1] with
// reciprocal() (math/reciprocal.h) and evaluates the degree-17 odd polynomial of Abramowitz
// and Stegun, Handbook of Mathematical Functions, 4.4.49 (|error| <= 2e-8 on [0, 1]).
// Measured against atan2 in double on 400 000 points: at most 2.97e-7 rad off, near +-pi
// (libm's atan2f: 2.26e-7 there; core/tests/reciprocal_test.cpp).
#pragma once

namespace swiftlet {

// The angle of (x, y) in [-pi, pi], radians, for max(|x|, |y|) up to 1e37. A point closer than
// 1e-37 to the origin gives 0, a NaN gives NaN, and the sign of a zero is ignored: (+-0, -1) is
// +pi.
float arctangent2(float y, float x);

}  // namespace swiftlet
