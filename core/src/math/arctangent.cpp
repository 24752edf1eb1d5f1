#include "swiftlet/math/arctangent.h"

#include "swiftlet/math/angle.h"
#include "swiftlet/math/reciprocal.h"

namespace swiftlet {

namespace {
constexpr float kHalfPi = 0.5f * kPi;

// atan(t) for t in [0, 1]: t (1 + a2 t^2 + ... + a16 t^16), A&S 4.4.49, Horner in t^2.
float arctangent_unit(float t) {
  constexpr float kA[] = {-0.3333314528f, 0.1999355085f, -0.1420889944f, 0.1065626393f,
                          -0.0752896400f, 0.0429096138f, -0.0161657367f, 0.0028662257f};
  const float t2 = t * t;
  float p = kA[7];
  for (int i = 6; i >= 0; --i) p = p * t2 + kA[i];
  return t + t * (p * t2);
}
}  // namespace

float arctangent2(float y, float x) {
  const float ax = x < 0.0f ? -x : x;
  const float ay = y < 0.0f ? -y : y;
  const bool steep = ay > ax;  // |angle from the x axis| above 45 deg: use the cotangent
  const float large = steep ? ay : ax;
  const float small = steep ? ax : ay;
  if (!(large >= kReciprocalMin)) {
    return large < kReciprocalMin ? 0.0f : x + y;  // too short to have a direction; a NaN stays one
  }
  float angle = arctangent_unit(small * reciprocal(large));
  if (steep) angle = kHalfPi - angle;
  if (x < 0.0f) angle = kPi - angle;
  return y < 0.0f ? -angle : angle;
}

}  // namespace swiftlet
