#include "swiftlet/link/messages.h"

#include <cmath>
#include <cstring>
#include <initializer_list>

#include "swiftlet/link/byte_io.h"

namespace swiftlet::link {

namespace {

std::int16_t to_i16(float v, float scale) {
  const float x = v * scale;
  if (!(x == x)) return 0;  // NaN
  if (x >= 32767.0f) return 32767;
  if (x <= -32767.0f) return -32767;
  return static_cast<std::int16_t>(std::lround(x));
}
std::uint16_t to_u16(float v, float scale) {
  const float x = v * scale;
  if (!(x > 0.0f)) return 0;  // negative or NaN
  if (x >= 65535.0f) return 65535;
  return static_cast<std::uint16_t>(std::lround(x));
}
std::uint16_t clamp_u16(std::uint32_t v) {
  return v > 65535u ? 65535u : static_cast<std::uint16_t>(v);
}

std::uint32_t float_bits(float v) {
  std::uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
float bits_float(std::uint32_t b) {
  float v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

// strnlen is POSIX, not standard C++ (and not in every freestanding libc): a bounded strlen.
std::size_t bounded_length(const char* s, std::size_t max) {
  std::size_t n = 0;
  while (n < max && s[n] != '\0') ++n;
  return n;
}

// A length-prefixed name: 1..kMaxNameLength printable ASCII bytes (u8 length, bytes).
void put_name(ByteWriter& w, const char* name) {
  const std::size_t n = bounded_length(name, kMaxNameLength + 1);
  if (n > kMaxNameLength) {
    w.fail();  // never silently truncate a name
    return;
  }
  w.u8(static_cast<std::uint8_t>(n));
  w.bytes(name, n);
}
LinkError get_name(ByteReader& r, char* out, bool allow_empty) {
  const std::uint8_t n = r.u8();
  if (!r.ok()) return LinkError::kBadLength;
  if (n > kMaxNameLength || (n == 0 && !allow_empty)) return LinkError::kOutOfRange;
  if (n > r.remaining()) return LinkError::kBadLength;
  r.bytes(out, n);
  out[n] = '\0';
  for (std::size_t i = 0; i < n; ++i) {
    if (out[i] < 0x21 || out[i] > 0x7e) return LinkError::kOutOfRange;  // printable, no spaces
  }
  return LinkError::kOk;
}

// A length-prefixed text of 0..max printable ASCII bytes, spaces allowed (units, descriptions).
void put_text(ByteWriter& w, const char* text, std::size_t max) {
  const std::size_t n = bounded_length(text, max + 1);
  if (n > max) {
    w.fail();
    return;
  }
  w.u8(static_cast<std::uint8_t>(n));
  w.bytes(text, n);
}
LinkError get_text(ByteReader& r, char* out, std::size_t max) {
  const std::uint8_t n = r.u8();
  if (!r.ok()) return LinkError::kBadLength;
  if (n > max) return LinkError::kOutOfRange;
  if (n > r.remaining()) return LinkError::kBadLength;
  r.bytes(out, n);
  out[n] = '\0';
  for (std::size_t i = 0; i < n; ++i) {
    if (out[i] < 0x20 || out[i] > 0x7e) return LinkError::kOutOfRange;
  }
  return LinkError::kOk;
}

LinkError finish(const ByteReader& r) {
  if (!r.ok()) return LinkError::kBadLength;
  return r.remaining() == 0 ? LinkError::kOk : LinkError::kBadLength;
}

}  // namespace

bool copy_name(char (&dst)[kMaxNameLength + 1], const char* name) {
  const std::size_t n = bounded_length(name, kMaxNameLength + 1);
  if (n > kMaxNameLength) return false;
  std::memcpy(dst, name, n);
  dst[n] = '\0';
  return true;
}

// --- Command -------------------------------------------------------------------------------

std::size_t encode(const CommandMessage& m, std::uint8_t* out, std::size_t capacity) {
  ByteWriter w(out, capacity);
  w.u16(to_u16(m.throttle, 65535.0f));
  w.i16(to_i16(m.roll, 32767.0f));
  w.i16(to_i16(m.pitch, 32767.0f));
  w.i16(to_i16(m.yaw, 32767.0f));
  w.u8(static_cast<std::uint8_t>(m.mode));
  w.u8(static_cast<std::uint8_t>((m.arm ? 1u : 0u) | (m.kill ? 2u : 0u)));
  return w.ok() ? w.size() : 0;
}

LinkError decode(const std::uint8_t* p, std::size_t size, CommandMessage& m) {
  if (size != kCommandPayloadSize) return LinkError::kBadLength;
  ByteReader r(p, size);
  CommandMessage c;
  c.throttle = static_cast<float>(r.u16()) * (1.0f / 65535.0f);
  const std::int16_t sticks[3] = {r.i16(), r.i16(), r.i16()};
  for (std::int16_t s : sticks) {
    if (s == -32768) return LinkError::kOutOfRange;
  }
  c.roll = static_cast<float>(sticks[0]) * (1.0f / 32767.0f);
  c.pitch = static_cast<float>(sticks[1]) * (1.0f / 32767.0f);
  c.yaw = static_cast<float>(sticks[2]) * (1.0f / 32767.0f);
  const std::uint8_t mode = r.u8();
  const std::uint8_t actions = r.u8();
  if (mode > 1 || (actions & ~3u) != 0) return LinkError::kOutOfRange;
  c.mode = static_cast<FlightMode>(mode);
  c.arm = (actions & 1u) != 0;
  c.kill = (actions & 2u) != 0;
  const LinkError e = finish(r);
  if (e == LinkError::kOk) m = c;
  return e;
}

// --- Heartbeat, StatusText -----------------------------------------------------------------

std::size_t encode(const HeartbeatMessage& m, std::uint8_t* out, std::size_t capacity) {
  ByteWriter w(out, capacity);
  w.u8(m.role);
  w.u8(m.state);
  w.u32(m.uptime_ms);
  return w.ok() ? w.size() : 0;
}

LinkError decode(const std::uint8_t* p, std::size_t size, HeartbeatMessage& m) {
  if (size != 6) return LinkError::kBadLength;
  ByteReader r(p, size);
  HeartbeatMessage h;
  h.role = r.u8();
  h.state = r.u8();
  h.uptime_ms = r.u32();
  if (h.role > 1 || (h.role == 0 && h.state > 2) ||
      (h.role == 1 && (h.state & ~kHeartbeatWantsVideo) != 0)) {
    return LinkError::kOutOfRange;
  }
  m = h;
  return LinkError::kOk;
}

std::size_t encode(const StatusTextMessage& m, std::uint8_t* out, std::size_t capacity) {
  const std::size_t n = bounded_length(m.text, kMaxStatusText + 1);
  if (n > kMaxStatusText || m.severity > 7) return 0;
  ByteWriter w(out, capacity);
  w.u8(m.severity);
  w.u8(static_cast<std::uint8_t>(n));
  w.bytes(m.text, n);
  return w.ok() ? w.size() : 0;
}

LinkError decode(const std::uint8_t* p, std::size_t size, StatusTextMessage& m) {
  ByteReader r(p, size);
  StatusTextMessage s;
  s.severity = r.u8();
  const std::uint8_t n = r.u8();
  if (!r.ok()) return LinkError::kBadLength;
  if (s.severity > 7 || n > kMaxStatusText) return LinkError::kOutOfRange;
  if (n != r.remaining()) return LinkError::kBadLength;
  r.bytes(s.text, n);
  s.text[n] = '\0';
  if (bounded_length(s.text, n) != n) return LinkError::kOutOfRange;  // embedded NUL
  m = s;
  return LinkError::kOk;
}

// --- Parameters ----------------------------------------------------------------------------

std::size_t encode(const ParamGetMessage& m, std::uint8_t* out, std::size_t capacity) {
  ByteWriter w(out, capacity);
  w.u16(m.index);
  put_name(w, m.name);
  return w.ok() ? w.size() : 0;
}

LinkError decode(const std::uint8_t* p, std::size_t size, ParamGetMessage& m) {
  ByteReader r(p, size);
  ParamGetMessage g;
  g.index = r.u16();
  LinkError e = get_name(r, g.name, true);
  if (e != LinkError::kOk) return e;
  if (g.index == 0xFFFF && g.name[0] == '\0') return LinkError::kOutOfRange;  // neither given
  e = finish(r);
  if (e == LinkError::kOk) m = g;
  return e;
}

std::size_t encode(const ParamSetMessage& m, std::uint8_t* out, std::size_t capacity) {
  ByteWriter w(out, capacity);
  put_name(w, m.name);
  w.u32(float_bits(m.value));
  return w.ok() ? w.size() : 0;
}

LinkError decode(const std::uint8_t* p, std::size_t size, ParamSetMessage& m) {
  ByteReader r(p, size);
  ParamSetMessage s;
  LinkError e = get_name(r, s.name, false);
  if (e != LinkError::kOk) return e;
  s.value = bits_float(r.u32());
  e = finish(r);
  if (e != LinkError::kOk) return e;
  if (!std::isfinite(s.value)) return LinkError::kOutOfRange;
  m = s;
  return LinkError::kOk;
}

std::size_t encode(const ParamValueMessage& m, std::uint8_t* out, std::size_t capacity) {
  ByteWriter w(out, capacity);
  w.u16(m.index);
  w.u16(m.count);
  put_name(w, m.name);
  w.u32(float_bits(m.value));
  w.u8(static_cast<std::uint8_t>(m.type));
  w.u8(static_cast<std::uint8_t>(m.result));
  w.u32(float_bits(m.default_value));
  w.u32(float_bits(m.min));
  w.u32(float_bits(m.max));
  put_text(w, m.unit, kMaxParamUnit);
  put_text(w, m.description, kMaxParamDescription);
  w.u8(m.boot_only ? 1 : 0);
  w.u32(float_bits(m.running));
  return w.ok() ? w.size() : 0;
}

LinkError decode(const std::uint8_t* p, std::size_t size, ParamValueMessage& m) {
  ByteReader r(p, size);
  ParamValueMessage v;
  v.index = r.u16();
  v.count = r.u16();
  LinkError e = get_name(r, v.name, false);
  if (e != LinkError::kOk) return e;
  v.value = bits_float(r.u32());
  const std::uint8_t type = r.u8();
  const std::uint8_t result = r.u8();
  v.default_value = bits_float(r.u32());
  v.min = bits_float(r.u32());
  v.max = bits_float(r.u32());
  e = get_text(r, v.unit, kMaxParamUnit);
  if (e == LinkError::kOk) e = get_text(r, v.description, kMaxParamDescription);
  const std::uint8_t flags = r.u8();
  v.running = bits_float(r.u32());
  if (e == LinkError::kOk) e = finish(r);
  if (e != LinkError::kOk) return e;
  // index 0xFFFF answers a request for an unknown name (result says why).
  const bool unknown = v.index == 0xFFFF && result != 0;
  if ((!unknown && v.index >= v.count) || type > 3 ||
      result > static_cast<std::uint8_t>(ParamError::kBootOnlyArmed) || flags > 1 ||
      !std::isfinite(v.running) || !std::isfinite(v.value) || !std::isfinite(v.default_value) ||
      !std::isfinite(v.min) || !std::isfinite(v.max) || v.min > v.max) {
    return LinkError::kOutOfRange;
  }
  v.type = static_cast<ParamType>(type);
  v.result = static_cast<ParamError>(result);
  v.boot_only = flags != 0;
  m = v;
  return LinkError::kOk;
}

// --- Telemetry -----------------------------------------------------------------------------
// Units on the wire (docs/protocol.md): quaternion 1/32767; rates and rate set-points 0.1 deg/s;
// angle set-points 0.1 deg (angle mode) or 0.1 deg/s (rate mode); PID terms of the loop feeding
// the mixer 1e-4 torque; angle-loop terms 0.1 deg/s; throttle, motors, S(e), hover 1/65535;
// loop rate 0.1 Hz; jitter and execution time us; battery mV, then its cells and level; height cm.

namespace {
constexpr std::uint8_t kTlmLinkFresh = 0x01, kTlmImuHealthy = 0x02, kTlmEstimatorReady = 0x04,
                       kTlmMixerSaturated = 0x08, kTlmAngleMode = 0x10, kTlmDataReady = 0x20;
constexpr std::uint16_t kAgeUnknown = 0xFFFF;  // sample-age fields: the sample's time is not known
std::uint16_t age_field(bool known, std::uint32_t us) {
  if (!known) return kAgeUnknown;
  return us >= kAgeUnknown ? static_cast<std::uint16_t>(kAgeUnknown - 1)
                           : static_cast<std::uint16_t>(us);
}
constexpr std::int16_t kNoHeight = -32768;  // height field: the drone has no height sensor
// Battery byte: cells in the low nibble (0: none sensed), the level (BatteryLevel) in bits 4-5.
constexpr unsigned kBatteryLevelShift = 4;
std::uint8_t battery_byte(const PortReadings& p) {
  const unsigned cells = p.battery_cells > 15 ? 15u : p.battery_cells;
  const unsigned level = cells == 0 ? 0u : static_cast<unsigned>(p.battery_level);
  return static_cast<std::uint8_t>(cells | (level << kBatteryLevelShift));
}
bool read_battery_byte(std::uint8_t b, PortReadings& p) {
  const unsigned cells = b & 0x0Fu, level = b >> kBatteryLevelShift;
  if (level > static_cast<unsigned>(BatteryLevel::kCritical) || (cells == 0 && level != 0)) {
    return false;
  }
  p.battery_cells = static_cast<std::uint8_t>(cells);
  p.battery_level = static_cast<BatteryLevel>(level);
  return true;
}
}  // namespace

std::size_t encode(const TelemetryMessage& m, std::uint8_t* out, std::size_t capacity) {
  const FlightTelemetry& f = m.flight;
  ByteWriter w(out, capacity);
  w.u32(f.tick);
  w.u8(static_cast<std::uint8_t>(f.state));
  w.u8(static_cast<std::uint8_t>(f.failsafe_phase));
  w.u8(static_cast<std::uint8_t>(f.arm_refusal));
  w.u8(static_cast<std::uint8_t>(f.last_disarm));
  w.u8(static_cast<std::uint8_t>(f.mode));
  w.u8(static_cast<std::uint8_t>(
      (f.link_fresh ? kTlmLinkFresh : 0) | (f.imu_healthy ? kTlmImuHealthy : 0) |
      (f.estimator_ready ? kTlmEstimatorReady : 0) | (f.mixer_saturated ? kTlmMixerSaturated : 0) |
      (f.target.angle_mode ? kTlmAngleMode : 0) |
      (f.loop.wake == WakeSource::kDataReady ? kTlmDataReady : 0)));
  w.i16(to_i16(f.attitude.w, 32767.0f));
  w.i16(to_i16(f.attitude.x, 32767.0f));
  w.i16(to_i16(f.attitude.y, 32767.0f));
  w.i16(to_i16(f.attitude.z, 32767.0f));
  for (float r : f.rate_dps) w.i16(to_i16(r, 10.0f));
  for (float a : {f.accel_m_s2.x, f.accel_m_s2.y, f.accel_m_s2.z}) w.i16(to_i16(a, 100.0f));
  w.i16(to_i16(f.target.roll, 10.0f));
  w.i16(to_i16(f.target.pitch, 10.0f));
  w.i16(to_i16(f.target.yaw_rate, 10.0f));
  w.u16(to_u16(f.throttle, 65535.0f));
  for (const AxisTerms& a : f.axes) {
    w.i16(to_i16(a.rate_setpoint, 10.0f));
    for (float t : {a.p, a.i, a.d, a.ff, a.brake, a.output}) w.i16(to_i16(t, 1e4f));
    for (float t : {a.angle_p, a.angle_i, a.angle_d, a.angle_brake}) w.i16(to_i16(t, 10.0f));
    w.u16(to_u16(a.selective_factor, 65535.0f));
  }
  for (float c : f.motors.command) w.u16(to_u16(c, 65535.0f));
  w.u16(to_u16(f.loop.rate_hz, 10.0f));
  w.u16(clamp_u16(f.loop.jitter_p50_us));
  w.u16(clamp_u16(f.loop.jitter_p99_us));
  w.u16(clamp_u16(f.loop.jitter_max_us));
  w.u16(clamp_u16(f.loop.exec_max_us));
  w.u32(f.loop.overruns);
  w.u16(age_field(f.loop.sample_age_known, f.loop.sample_age_p50_us));
  w.u16(age_field(f.loop.sample_age_known, f.loop.sample_age_p99_us));
  w.u16(to_u16(f.hover_throttle, 65535.0f));
  w.u32(f.imu_errors);
  w.u32(f.param_version);
  w.u32(f.command_sequence);
  w.u16(to_u16(m.port.battery_v, 1000.0f));
  w.u8(battery_byte(m.port));
  w.i16(m.has_height() ? to_i16(m.port.height_m, 100.0f) : kNoHeight);
  w.u32(m.link.received);
  w.u32(m.link.rejected);
  w.u16(m.link.command_age_ms);
  w.u8(m.link.has_pilot ? 1 : 0);
  w.u32(m.link.has_pilot ? m.link.pilot : 0);
  return w.ok() ? w.size() : 0;
}

LinkError decode(const std::uint8_t* p, std::size_t size, TelemetryMessage& m) {
  if (size != kTelemetryPayloadSize) return LinkError::kBadLength;
  ByteReader r(p, size);
  TelemetryMessage t;
  FlightTelemetry& f = t.flight;
  f.tick = r.u32();
  const std::uint8_t state = r.u8(), phase = r.u8(), refusal = r.u8(), disarm = r.u8(),
                     mode = r.u8(), flags = r.u8();
  if (state > 2 || phase > 2 || refusal > 7 || disarm > 4 || mode > 1 || (flags & ~0x3Fu) != 0) {
    return LinkError::kOutOfRange;
  }
  f.state = static_cast<FlightState>(state);
  f.failsafe_phase = static_cast<FailsafePhase>(phase);
  f.arm_refusal = static_cast<ArmRefusal>(refusal);
  f.last_disarm = static_cast<DisarmReason>(disarm);
  f.mode = static_cast<FlightMode>(mode);
  f.link_fresh = (flags & kTlmLinkFresh) != 0;
  f.imu_healthy = (flags & kTlmImuHealthy) != 0;
  f.estimator_ready = (flags & kTlmEstimatorReady) != 0;
  f.mixer_saturated = (flags & kTlmMixerSaturated) != 0;
  f.target.angle_mode = (flags & kTlmAngleMode) != 0;
  f.loop.wake = (flags & kTlmDataReady) != 0 ? WakeSource::kDataReady : WakeSource::kTimer;
  const float q = 1.0f / 32767.0f;
  f.attitude = {r.i16() * q, r.i16() * q, r.i16() * q, r.i16() * q};
  for (float& rate : f.rate_dps) rate = r.i16() * 0.1f;
  for (float* a : {&f.accel_m_s2.x, &f.accel_m_s2.y, &f.accel_m_s2.z}) *a = r.i16() * 0.01f;
  f.target.roll = r.i16() * 0.1f;
  f.target.pitch = r.i16() * 0.1f;
  f.target.yaw_rate = r.i16() * 0.1f;
  f.throttle = r.u16() * (1.0f / 65535.0f);
  for (AxisTerms& a : f.axes) {
    a.rate_setpoint = r.i16() * 0.1f;
    for (float* term : {&a.p, &a.i, &a.d, &a.ff, &a.brake, &a.output}) *term = r.i16() * 1e-4f;
    for (float* term : {&a.angle_p, &a.angle_i, &a.angle_d, &a.angle_brake}) *term = r.i16() * 0.1f;
    a.selective_factor = r.u16() * (1.0f / 65535.0f);
  }
  for (float& c : f.motors.command) c = r.u16() * (1.0f / 65535.0f);
  f.loop.rate_hz = r.u16() * 0.1f;
  f.loop.jitter_p50_us = r.u16();
  f.loop.jitter_p99_us = r.u16();
  f.loop.jitter_max_us = r.u16();
  f.loop.exec_max_us = r.u16();
  f.loop.overruns = r.u32();
  const std::uint16_t age_p50 = r.u16(), age_p99 = r.u16();
  f.loop.sample_age_known = age_p50 != kAgeUnknown;
  f.loop.sample_age_p50_us = f.loop.sample_age_known ? age_p50 : 0;
  f.loop.sample_age_p99_us = f.loop.sample_age_known ? age_p99 : 0;
  f.hover_throttle = r.u16() * (1.0f / 65535.0f);
  f.imu_errors = r.u32();
  f.param_version = r.u32();
  f.command_sequence = r.u32();
  t.port.battery_v = r.u16() * 1e-3f;
  if (!read_battery_byte(r.u8(), t.port)) return LinkError::kOutOfRange;
  const std::int16_t height_cm = r.i16();
  t.port.height_m =
      height_cm == kNoHeight ? std::numeric_limits<float>::quiet_NaN() : height_cm * 0.01f;
  t.link.received = r.u32();
  t.link.rejected = r.u32();
  t.link.command_age_ms = r.u16();
  const std::uint8_t has_pilot = r.u8();
  t.link.pilot = r.u32();
  if (has_pilot > 1 || (has_pilot == 0 && t.link.pilot != 0)) return LinkError::kOutOfRange;
  t.link.has_pilot = has_pilot == 1;
  const LinkError e = finish(r);
  if (e == LinkError::kOk) m = t;
  return e;
}

}  // namespace swiftlet::link
