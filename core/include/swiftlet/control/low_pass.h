// First-order (PT1) low-pass filter, y += alpha (x - y), generic over float and Fixed<F>.
#pragma once

#include "swiftlet/math/scalar.h"

namespace swiftlet {

// alpha = dt / (dt + RC) with RC = 1 / (2 pi fc): the bilinear-free backward-Euler
// discretisation of 1 / (RC s + 1). fc <= 0 disables the filter (alpha = 1).
// Called at configuration time only: it divides.
float pt1_alpha(float cutoff_hz, float sample_rate_hz);

template <typename T>
class LowPass {
 public:
  void configure(float cutoff_hz, float sample_rate_hz) {
    alpha_ = T(pt1_alpha(cutoff_hz, sample_rate_hz));
  }
  void set_alpha(T alpha) { alpha_ = alpha; }
  void reset(T value = T(0.0f)) { state_ = value; }
  T apply(T input) {
    state_ += alpha_ * (input - state_);
    return state_;
  }
  T value() const { return state_; }

 private:
  T alpha_ = T(1.0f);
  T state_ = T(0.0f);
};

}  // namespace swiftlet
