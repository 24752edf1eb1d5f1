// Selective derivative scaling S(e) of the hybrid PID (seed paper, eq. 2-3), e in degrees:
//
//   S(e) = min(1, max(0, 10 / ((|e - c| * |e + c| * sigma) + 1) * 5))
//
// read with C precedence: (10 / (X + 1)) * 5 with X = |e - c| |e + c| sigma. The D term is
// kept at full strength while the error is near +-c and fades as |e| grows, so a large error
// is corrected quickly and damping returns as the vehicle approaches the set-point.
// Paper constants: roll c = 3 deg, sigma = 0.2; pitch c = 5 deg, sigma = 0.067. The 10 and 5
// are parameters too (`numerator`, `gain`).
#pragma once

#include "swiftlet/math/scalar.h"

namespace swiftlet {

struct SelectiveDerivativeSettings {
  bool enabled = false;     // false: S == 1 (classical D)
  float center_deg = 3.0f;  // c, degrees
  float sigma = 0.2f;       // sigma, 1/deg^2
  float numerator = 10.0f;  // the paper's 10
  float gain = 5.0f;        // the paper's 5
};

template <typename T>
class SelectiveDerivative {
 public:
  void configure(const SelectiveDerivativeSettings& s) {
    enabled_ = s.enabled;
    center_ = T(s.center_deg);
    sigma_ = T(s.sigma);
    k_ = T(s.numerator * s.gain);
  }

  T factor(T error_deg) const {
    if (!enabled_) return T(1.0f);
    if (k_ <= T(0.0f)) return T(0.0f);  // max(0, .): X + 1 > 0, so the sign is k's
    const T x = abs_of(error_deg - center_) * abs_of(error_deg + center_) * sigma_;
    const T denominator = x + T(1.0f);
    // min(1, k / d): the S3 FPU has no divide instruction, so 1 when it clips (most of the
    // flight), else k times the reciprocal of d.
    if (denominator <= k_) return T(1.0f);
    return quotient_of(k_, denominator);
  }

 private:
  bool enabled_ = false;
  T center_ = T(0.0f);
  T sigma_ = T(0.0f);
  T k_ = T(50.0f);
};

}  // namespace swiftlet
