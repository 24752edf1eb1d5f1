#include "swiftlet/math/angle.h"

#include <cmath>

namespace swiftlet {

float wrap_pi(float rad) {
  // One floor instead of a loop (bounded time); the constant reciprocal folds at compile time.
  float wrapped = rad - kTwoPi * std::floor((rad + kPi) * (1.0f / kTwoPi));
  if (wrapped <= -kPi) wrapped += kTwoPi;  // (-pi, pi]: map -pi to +pi
  return wrapped;
}

float wrap_180(float deg) {
  float wrapped = deg - 360.0f * std::floor((deg + 180.0f) * (1.0f / 360.0f));
  if (wrapped <= -180.0f) wrapped += 360.0f;
  return wrapped;
}

}  // namespace swiftlet
