#include "swiftlet/control/mixer.h"

#include "swiftlet/math/scalar.h"

namespace swiftlet {

namespace {
// Factors per mixer.h: roll = -y, pitch = +x (unit magnitude), yaw = +1 for CCW propellers.
constexpr MotorFactors kQuadX[kMotorCount] = {
    {-1.0f, +1.0f, +1.0f},  // M1 front right, CCW
    {-1.0f, -1.0f, -1.0f},  // M2 rear right, CW
    {+1.0f, -1.0f, +1.0f},  // M3 rear left, CCW
    {+1.0f, +1.0f, -1.0f},  // M4 front left, CW
};
constexpr MotorFactors kQuadPlus[kMotorCount] = {
    {0.0f, +1.0f, +1.0f},  // M1 front, CCW
    {-1.0f, 0.0f, -1.0f},  // M2 right, CW
    {0.0f, -1.0f, +1.0f},  // M3 rear, CCW
    {+1.0f, 0.0f, -1.0f},  // M4 left, CW
};

// The yaw cut in Mixer::mix relies on every yaw factor being +1 or -1.
constexpr bool unit_yaw(const MotorFactors (&table)[kMotorCount]) {
  for (const MotorFactors& m : table) {
    if (m.yaw != 1.0f && m.yaw != -1.0f) return false;
  }
  return true;
}
static_assert(unit_yaw(kQuadX) && unit_yaw(kQuadPlus));

// Below this, a yaw command moves no motor by a representable amount: never cut.
constexpr float kNoYaw = 1e-30f;

struct Spread {
  float low;
  float high;
};

Spread spread_of(const float (&v)[kMotorCount]) {
  Spread s{v[0], v[0]};
  for (int m = 1; m < kMotorCount; ++m) {
    s.low = min_of(s.low, v[m]);
    s.high = max_of(s.high, v[m]);
  }
  return s;
}
}  // namespace

const MotorFactors* motor_factors(MixerGeometry geometry) {
  return geometry == MixerGeometry::kQuadPlus ? kQuadPlus : kQuadX;
}

void Mixer::configure(const MixerSettings& s) {
  s_ = s;
  s_.idle = clamp_of(s.idle, 0.0f, 0.49f);
  factors_ = motor_factors(s.geometry);
}

MixerResult Mixer::mix(const MixerInput& in) const {
  MixerResult r;
  const MotorFactors* f = factors_ != nullptr ? factors_ : kQuadX;
  const float range = 1.0f - s_.idle;

  // Step 1: fit roll/pitch, then yaw, into the usable range. Each is recomputed only when it
  // was cut, so the usual tick mixes once.
  float attitude[kMotorCount];
  for (int m = 0; m < kMotorCount; ++m) attitude[m] = f[m].roll * in.roll + f[m].pitch * in.pitch;
  const Spread rp = spread_of(attitude);
  const float rp_width = rp.high - rp.low;
  if (rp_width > range) {
    // saturation only, and rp_width > range >= 0.51: within reciprocal()'s domain
    r.attitude_scale = quotient_of(range, rp_width);
    r.saturated = true;
    const float roll = in.roll * r.attitude_scale;
    const float pitch = in.pitch * r.attitude_scale;
    for (int m = 0; m < kMotorCount; ++m) attitude[m] = f[m].roll * roll + f[m].pitch * pitch;
  }

  float motor[kMotorCount];
  for (int m = 0; m < kMotorCount; ++m) motor[m] = attitude[m] + f[m].yaw * in.yaw;
  Spread final_spread = spread_of(motor);
  const float yaw_magnitude = abs_of(in.yaw);
  if (final_spread.high - final_spread.low > range && yaw_magnitude > kNoYaw) {
    // Largest yaw scale k in [0, 1] keeping every motor pair within range. Yaw factors are +-1,
    // so the pair that overflows first is the highest motor yawing with the command and the
    // lowest yawing against it: a_with - a_against + 2 |yaw| k <= range. One reciprocal, only
    // when yaw must be cut.
    float high_with = -1e30f;
    float low_against = 1e30f;
    for (int m = 0; m < kMotorCount; ++m) {
      if (f[m].yaw * in.yaw > 0.0f) {
        high_with = max_of(high_with, attitude[m]);
      } else {
        low_against = min_of(low_against, attitude[m]);
      }
    }
    const float room = max_of(0.0f, range - (high_with - low_against));
    r.yaw_scale = min_of(1.0f, room * 0.5f * reciprocal(yaw_magnitude));
    r.saturated = true;
    const float yaw = in.yaw * r.yaw_scale;
    for (int m = 0; m < kMotorCount; ++m) motor[m] = attitude[m] + f[m].yaw * yaw;
    final_spread = spread_of(motor);
  }

  // Step 2: shift the collective so every motor lies in [idle, 1].
  const float requested = clamp_of(in.throttle, 0.0f, 1.0f);
  float throttle = s_.idle + requested * range;  // stick 0..1 -> idle..1
  const float min_throttle = s_.idle - final_spread.low;
  const float max_throttle = 1.0f - final_spread.high;
  if (throttle < min_throttle) {
    if (s_.air_mode) {
      throttle = min_throttle;
    }
    r.saturated = r.saturated || !s_.air_mode;
  } else if (throttle > max_throttle) {
    throttle = max_throttle;
    r.saturated = true;
  }
  r.throttle = throttle;
  for (int m = 0; m < kMotorCount; ++m) {
    r.motors.command[static_cast<unsigned>(m)] = clamp_of(throttle + motor[m], s_.idle, 1.0f);
  }
  return r;
}

}  // namespace swiftlet
