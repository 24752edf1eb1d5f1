#include "swiftlet/control/low_pass.h"

#include "swiftlet/math/angle.h"

namespace swiftlet {

float pt1_alpha(float cutoff_hz, float sample_rate_hz) {
  if (cutoff_hz <= 0.0f || sample_rate_hz <= 0.0f) return 1.0f;
  const float omega_dt = kTwoPi * cutoff_hz / sample_rate_hz;  // dt / RC
  return omega_dt / (omega_dt + 1.0f);
}

}  // namespace swiftlet
