#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "swiftlet/link/authenticator.h"
#include "swiftlet/link/messages.h"
#include "swiftlet/link/sender_table.h"
#include "swiftlet/params/parameters.h"
#include "swiftlet/testing/test_link.h"

namespace swiftlet::link {
namespace {

std::vector<std::uint8_t> packet(MessageType type, const std::uint8_t* payload, std::size_t n,
                                 bool signed_packet = false) {
  Header h;
  h.type = type;
  h.flags = signed_packet ? kFlagSigned : 0;
  h.sequence = 7;
  h.timestamp_us = 123456;
  h.sender = 0xA1B2C3D4u;
  h.session = 0x01020304u;
  std::vector<std::uint8_t> p(kMaxPacket);
  const std::size_t size = frame(h, payload, n, p.data(), p.size());
  EXPECT_GT(size, 0u);
  p.resize(size + (signed_packet ? kAuthSize : 0));
  return p;
}

TEST(Protocol, HeaderRoundTrip) {
  const std::uint8_t payload[3] = {1, 2, 3};
  const auto p = packet(MessageType::kHeartbeat, payload, 3);
  ASSERT_EQ(p.size(), kHeaderSize + 3);
  EXPECT_EQ(p[0], 'S');
  EXPECT_EQ(p[1], 'W');
  Header h;
  ASSERT_EQ(parse_header(p.data(), p.size(), h), LinkError::kOk);
  EXPECT_EQ(h.type, MessageType::kHeartbeat);
  EXPECT_EQ(h.payload_length, 3u);
  EXPECT_EQ(h.sequence, 7u);
  EXPECT_EQ(h.timestamp_us, 123456u);
  EXPECT_EQ(h.sender, 0xA1B2C3D4u);
  EXPECT_EQ(h.session, 0x01020304u);
  EXPECT_FALSE(h.is_signed());
  EXPECT_FALSE(h.from_drone());
}

TEST(Protocol, EveryMalformedHeaderHasItsError) {
  const std::uint8_t payload[4] = {};
  const auto good = packet(MessageType::kCommand, payload, 4);
  Header h;
  auto with = [&](std::size_t at, std::uint8_t v) {
    auto p = good;
    p[at] = v;
    return parse_header(p.data(), p.size(), h);
  };
  EXPECT_EQ(parse_header(good.data(), kHeaderSize - 1, h), LinkError::kTooShort);
  EXPECT_EQ(parse_header(good.data(), good.size() - 1, h), LinkError::kTooShort);
  auto longer = good;
  longer.push_back(0);
  EXPECT_EQ(parse_header(longer.data(), longer.size(), h), LinkError::kTooLong);
  std::vector<std::uint8_t> huge(kMaxPacket + 1);
  EXPECT_EQ(parse_header(huge.data(), huge.size(), h), LinkError::kTooLong);
  EXPECT_EQ(with(0, 'X'), LinkError::kBadMagic);
  EXPECT_EQ(with(2, kVersion + 1), LinkError::kBadVersion);
  EXPECT_EQ(with(2, 1),
            LinkError::kBadVersion);  // version 1 telemetry had no height: refused, not misread
  EXPECT_EQ(with(2, 2), LinkError::kBadVersion);  // version 2 had no sender or session
  EXPECT_EQ(with(3, 0), LinkError::kUnknownType);
  EXPECT_EQ(with(3, 200), LinkError::kUnknownType);
  EXPECT_EQ(with(3, 9), LinkError::kOk);  // video chunk (its payload: video_chunk.h)
  EXPECT_EQ(with(3, 10), LinkError::kUnknownType);
  EXPECT_EQ(with(4, 0x80), LinkError::kBadFlags);
  EXPECT_EQ(with(4, 0x04), LinkError::kBadFlags);
  EXPECT_EQ(with(4, kFlagFromDrone), LinkError::kOk);
  EXPECT_EQ(with(5, 1), LinkError::kBadFlags);
  EXPECT_EQ(with(4, kFlagSigned), LinkError::kTooShort);  // signed but no auth trailer
  EXPECT_EQ(parse_header(nullptr, 0, h), LinkError::kTooShort);
}

TEST(Protocol, CommandRoundTripsWithinQuantisation) {
  CommandMessage c;
  c.throttle = 0.613f;
  c.roll = -0.25f;
  c.pitch = 0.999f;
  c.yaw = -1.0f;
  c.mode = FlightMode::kRate;
  c.arm = true;
  std::uint8_t buf[64];
  ASSERT_EQ(encode(c, buf, sizeof buf), kCommandPayloadSize);
  CommandMessage d;
  ASSERT_EQ(decode(buf, kCommandPayloadSize, d), LinkError::kOk);
  EXPECT_NEAR(d.throttle, c.throttle, 1.0f / 65535.0f);
  EXPECT_NEAR(d.roll, c.roll, 1.0f / 32767.0f);
  EXPECT_NEAR(d.pitch, c.pitch, 1.0f / 32767.0f);
  EXPECT_FLOAT_EQ(d.yaw, -1.0f);
  EXPECT_EQ(d.mode, FlightMode::kRate);
  EXPECT_TRUE(d.arm);
  EXPECT_FALSE(d.kill);
  // Out-of-range inputs saturate on encode.
  c.throttle = 7.0f;
  c.roll = std::numeric_limits<float>::quiet_NaN();
  encode(c, buf, sizeof buf);
  decode(buf, kCommandPayloadSize, d);
  EXPECT_FLOAT_EQ(d.throttle, 1.0f);
  EXPECT_FLOAT_EQ(d.roll, 0.0f);
}

TEST(Protocol, CommandRejectsBadFieldsAndLengths) {
  std::uint8_t buf[16];
  ASSERT_EQ(encode(CommandMessage{}, buf, sizeof buf), kCommandPayloadSize);
  CommandMessage d;
  EXPECT_EQ(decode(buf, kCommandPayloadSize - 1, d), LinkError::kBadLength);
  EXPECT_EQ(decode(buf, kCommandPayloadSize + 1, d), LinkError::kBadLength);
  auto bad = [&](std::size_t at, std::uint8_t v) {
    std::uint8_t p[kCommandPayloadSize];
    std::memcpy(p, buf, sizeof p);
    p[at] = v;
    return decode(p, sizeof p, d);
  };
  EXPECT_EQ(bad(8, 2), LinkError::kOutOfRange);     // mode
  EXPECT_EQ(bad(9, 0x04), LinkError::kOutOfRange);  // unknown action bit
  std::uint8_t p[kCommandPayloadSize];
  std::memcpy(p, buf, sizeof p);
  p[2] = 0x00;
  p[3] = 0x80;  // roll = -32768
  EXPECT_EQ(decode(p, sizeof p, d), LinkError::kOutOfRange);
  std::uint8_t tiny[4];
  EXPECT_EQ(encode(CommandMessage{}, tiny, sizeof tiny), 0u);  // never overflows
}

TEST(Protocol, ParameterMessagesRoundTripAndValidateNames) {
  std::uint8_t buf[64];
  ParamSetMessage s;
  std::strcpy(s.name, "ang.roll.kp");
  s.value = 4.5f;
  const std::size_t n = encode(s, buf, sizeof buf);
  ASSERT_GT(n, 0u);
  ParamSetMessage s2;
  ASSERT_EQ(decode(buf, n, s2), LinkError::kOk);
  EXPECT_STREQ(s2.name, "ang.roll.kp");
  EXPECT_FLOAT_EQ(s2.value, 4.5f);
  buf[1] = ' ';  // a space inside the name
  EXPECT_EQ(decode(buf, n, s2), LinkError::kOutOfRange);
  buf[0] = 200;  // name length beyond the maximum
  EXPECT_EQ(decode(buf, n, s2), LinkError::kOutOfRange);
  s.value = std::numeric_limits<float>::infinity();
  const std::size_t m = encode(s, buf, sizeof buf);
  EXPECT_EQ(decode(buf, m, s2), LinkError::kOutOfRange);

  ParamValueMessage v;
  v.index = 3;
  v.count = 70;
  std::strcpy(v.name, "ctl.rate_hz");
  v.value = 400.0f;
  v.type = ParamType::kFloat;
  v.result = ParamError::kOutOfRange;
  const std::size_t k = encode(v, buf, sizeof buf);
  ParamValueMessage v2;
  ASSERT_EQ(decode(buf, k, v2), LinkError::kOk);
  EXPECT_EQ(v2.index, 3);
  EXPECT_EQ(v2.result, ParamError::kOutOfRange);
  v.index = 70;  // index must be < count
  EXPECT_EQ(decode(buf, encode(v, buf, sizeof buf), v2), LinkError::kOutOfRange);

  ParamGetMessage g;  // neither an index nor a name
  EXPECT_EQ(decode(buf, encode(g, buf, sizeof buf), g), LinkError::kOutOfRange);
  std::memset(g.name, 'a', kMaxNameLength + 1);  // 25 chars: refused, never truncated
  EXPECT_EQ(encode(g, buf, sizeof buf), 0u);
}

TEST(Protocol, StatusTextAndHeartbeat) {
  std::uint8_t buf[128];
  StatusTextMessage t;
  t.severity = 4;
  std::strcpy(t.text, "arming refused: tilted too far");
  const std::size_t n = encode(t, buf, sizeof buf);
  StatusTextMessage t2;
  ASSERT_EQ(decode(buf, n, t2), LinkError::kOk);
  EXPECT_STREQ(t2.text, t.text);
  buf[5] = '\0';  // embedded NUL
  EXPECT_EQ(decode(buf, n, t2), LinkError::kOutOfRange);
  EXPECT_EQ(decode(buf, n - 1, t2), LinkError::kBadLength);

  HeartbeatMessage h{0, 1, 5000};
  HeartbeatMessage h2;
  ASSERT_EQ(decode(buf, encode(h, buf, sizeof buf), h2), LinkError::kOk);
  EXPECT_EQ(h2.uptime_ms, 5000u);
  h.state = 7;
  EXPECT_EQ(decode(buf, encode(h, buf, sizeof buf), h2), LinkError::kOutOfRange);
}

TEST(Protocol, TelemetryIsOneSnapshotUnder256BytesAndRoundTrips) {
  TelemetryMessage m;
  FlightTelemetry& f = m.flight;
  f.tick = 123456;
  f.state = FlightState::kFailsafe;
  f.failsafe_phase = FailsafePhase::kDescend;
  f.arm_refusal = ArmRefusal::kLoopRateLow;
  f.link_fresh = true;
  f.mixer_saturated = true;
  f.target.angle_mode = true;
  f.attitude = normalized(Quaternion{0.9f, 0.1f, -0.3f, 0.2f});
  f.rate_dps[0] = -123.4f;
  f.accel_m_s2 = {0.37f, -1.25f, -9.81f};
  f.target.roll = 12.5f;
  f.throttle = 0.55f;
  f.axes[1].p = 0.0123f;
  f.axes[1].output = -0.4567f;
  f.axes[0].selective_factor = 0.63f;
  f.motors.command = {0.1f, 0.5f, 0.75f, 1.0f};
  f.loop.rate_hz = 399.8f;
  f.loop.jitter_p99_us = 42;
  f.loop.overruns = 3;
  f.loop.wake = WakeSource::kDataReady;
  f.loop.sample_age_known = true;
  f.loop.sample_age_p50_us = 17;
  f.loop.sample_age_p99_us = 70000;  // beyond 16 bits: clamped, never read as "unknown"
  m.port.battery_v = 3.912f;
  m.port.battery_cells = 3;
  m.port.battery_level = BatteryLevel::kLow;
  m.port.height_m = -1.23f;
  m.link.rejected = 17;
  m.link.has_pilot = true;
  m.link.pilot = 0xCAFEF00Du;
  std::uint8_t buf[kMaxTelemetryPacket];
  const std::size_t n = encode(m, buf, sizeof buf);
  ASSERT_EQ(n, kTelemetryPayloadSize);
  EXPECT_LE(kHeaderSize + n + kAuthSize, kMaxTelemetryPacket);
  TelemetryMessage d;
  ASSERT_EQ(decode(buf, n, d), LinkError::kOk);
  EXPECT_EQ(d.flight.tick, 123456u);
  EXPECT_EQ(d.flight.state, FlightState::kFailsafe);
  EXPECT_EQ(d.flight.failsafe_phase, FailsafePhase::kDescend);
  EXPECT_EQ(d.flight.arm_refusal, ArmRefusal::kLoopRateLow);
  EXPECT_TRUE(d.flight.link_fresh && d.flight.mixer_saturated && d.flight.target.angle_mode);
  EXPECT_FALSE(d.flight.imu_healthy);
  EXPECT_EQ(d.flight.loop.wake, WakeSource::kDataReady);
  EXPECT_TRUE(d.flight.loop.sample_age_known);
  EXPECT_EQ(d.flight.loop.sample_age_p50_us, 17u);
  EXPECT_EQ(d.flight.loop.sample_age_p99_us, 65534u);
  EXPECT_NEAR(d.flight.attitude.y, f.attitude.y, 1.0f / 32767.0f);
  EXPECT_NEAR(d.flight.rate_dps[0], -123.4f, 0.05f);
  EXPECT_NEAR(d.flight.accel_m_s2.x, 0.37f, 0.005f);
  EXPECT_NEAR(d.flight.accel_m_s2.y, -1.25f, 0.005f);
  EXPECT_NEAR(d.flight.accel_m_s2.z, -9.81f, 0.005f);
  EXPECT_NEAR(d.flight.target.roll, 12.5f, 0.05f);
  EXPECT_NEAR(d.flight.axes[1].p, 0.0123f, 1e-4f);
  EXPECT_NEAR(d.flight.axes[1].output, -0.4567f, 1e-4f);
  EXPECT_NEAR(d.flight.axes[0].selective_factor, 0.63f, 1e-4f);
  EXPECT_NEAR(d.flight.motors.command[2], 0.75f, 1e-4f);
  EXPECT_NEAR(d.flight.loop.rate_hz, 399.8f, 0.05f);
  EXPECT_EQ(d.flight.loop.jitter_p99_us, 42u);
  EXPECT_EQ(d.flight.loop.overruns, 3u);
  EXPECT_NEAR(d.port.battery_v, 3.912f, 1e-3f);
  EXPECT_EQ(d.port.battery_cells, 3);
  EXPECT_EQ(d.port.battery_level, BatteryLevel::kLow);
  EXPECT_NEAR(d.port.height_m, -1.23f, 0.005f);
  EXPECT_EQ(d.link.rejected, 17u);
  EXPECT_TRUE(d.link.has_pilot);
  EXPECT_EQ(d.link.pilot, 0xCAFEF00Du);
  m.port.height_m = std::numeric_limits<float>::quiet_NaN();  // no height sensor
  TelemetryMessage none;
  ASSERT_EQ(decode(buf, encode(m, buf, sizeof buf), none), LinkError::kOk);
  EXPECT_FALSE(none.has_height());
  EXPECT_TRUE(d.has_height());
  buf[n - 5] = 2;  // the has-pilot flag is 0 or 1
  EXPECT_EQ(decode(buf, n, d), LinkError::kOutOfRange);
  buf[n - 5] = 1;
  const std::size_t battery_byte = n - 18;  // after the battery's mV, before height and the link
  ASSERT_EQ(buf[battery_byte], 0x13);       // 3 cells, level 1 (low)
  buf[battery_byte] = 0x33;                 // level 3 does not exist
  EXPECT_EQ(decode(buf, n, d), LinkError::kOutOfRange);
  buf[battery_byte] = 0x20;  // a level without a battery
  EXPECT_EQ(decode(buf, n, d), LinkError::kOutOfRange);
  buf[battery_byte] = 0x23;
  ASSERT_EQ(decode(buf, n, d), LinkError::kOk);
  EXPECT_EQ(d.port.battery_level, BatteryLevel::kCritical);
  m.port.battery_cells = 0;  // none sensed: sent as no level, whatever the field holds
  TelemetryMessage no_battery;
  ASSERT_EQ(decode(buf, encode(m, buf, sizeof buf), no_battery), LinkError::kOk);
  EXPECT_EQ(no_battery.port.battery_cells, 0);
  EXPECT_EQ(no_battery.port.battery_level, BatteryLevel::kOk);
  buf[4] = 9;  // state out of range
  EXPECT_EQ(decode(buf, n, d), LinkError::kOutOfRange);
  EXPECT_EQ(decode(buf, n - 1, d), LinkError::kBadLength);
}

TEST(Protocol, ParamValueCarriesTheDronesDescriptionOfTheParameter) {
  ParamValueMessage v;
  v.index = 3;
  v.count = 70;
  copy_name(v.name, "rate.roll.kp");
  v.value = 0.003f;
  v.default_value = 0.0025f;
  v.min = 0.0f;
  v.max = 0.05f;
  std::strcpy(v.unit, "torque/(deg/s)");
  std::strcpy(v.description, "proportional gain");
  v.boot_only = true;
  v.running = 0.002f;
  v.result = ParamError::kBootOnlyArmed;
  std::uint8_t buf[kMaxPacket];
  const std::size_t n = encode(v, buf, sizeof buf);
  ASSERT_GT(n, 0u);
  ParamValueMessage d;
  ASSERT_EQ(decode(buf, n, d), LinkError::kOk);
  EXPECT_TRUE(d.boot_only);
  EXPECT_FLOAT_EQ(d.running, 0.002f);
  EXPECT_EQ(d.result, ParamError::kBootOnlyArmed);
  buf[n - 5] = 2;  // the boot-only byte is 0 or 1
  EXPECT_EQ(decode(buf, n, d), LinkError::kOutOfRange);
  buf[n - 5] = 1;
  ASSERT_EQ(decode(buf, n, d), LinkError::kOk);
  EXPECT_FLOAT_EQ(d.default_value, 0.0025f);
  EXPECT_FLOAT_EQ(d.max, 0.05f);
  EXPECT_STREQ(d.unit, "torque/(deg/s)");
  EXPECT_STREQ(d.description, "proportional gain");
  EXPECT_EQ(decode(buf, n - 1, d), LinkError::kBadLength);
  ParamValueMessage inverted = v;
  inverted.min = 1.0f;  // min > max
  EXPECT_EQ(decode(buf, encode(inverted, buf, sizeof buf), d), LinkError::kOutOfRange);
  std::strcpy(v.description, "bad \x01 byte");
  EXPECT_EQ(decode(buf, encode(v, buf, sizeof buf), d), LinkError::kOutOfRange);
}

// Every parameter's unit and description fit the message, in printable ASCII.
TEST(Protocol, EveryParametersTextsFitAParamValue) {
  for (int i = 0; i < kParamCount; ++i) {
    const ParamDef& d = param_def(i);
    EXPECT_LE(std::strlen(d.unit), kMaxParamUnit) << d.name;
    EXPECT_LE(std::strlen(d.description), kMaxParamDescription) << d.name;
    for (const char* c = d.description; *c != '\0'; ++c)
      EXPECT_TRUE(*c >= 0x20 && *c <= 0x7e) << d.name;
    for (const char* c = d.unit; *c != '\0'; ++c) EXPECT_TRUE(*c >= 0x20 && *c <= 0x7e) << d.name;
  }
}

using XorMac = testing::ToyMac;

constexpr std::uint32_t kSender = 0x11111111u;
constexpr std::uint32_t kSession = 0x5e551011u;

std::vector<std::uint8_t> signed_command(std::uint64_t counter, const MessageAuthenticator& mac,
                                         std::uint32_t sender = kSender,
                                         std::uint32_t session = kSession) {
  std::uint8_t payload[kCommandPayloadSize];
  encode(CommandMessage{}, payload, sizeof payload);
  return testing::datagram(testing::ground_header(MessageType::kCommand, sender, session), payload,
                           sizeof payload, counter, mac);
}

// The toy MAC, counting how often a tag is computed (what a datagram costs the receiver).
struct CountingMac final : MessageAuthenticator {
  XorMac inner{7};
  mutable int calls = 0;
  void tag(const std::uint8_t* data, std::size_t size, std::uint8_t out[kTagSize]) const override {
    ++calls;
    inner.tag(data, size, out);
  }
};

// What the drone admits: ground datagrams, signed, for its session.
AdmissionPolicy at_drone() {
  AdmissionPolicy p;
  p.session = kSession;
  return p;
}

// admit() then, for a datagram it passes, accept() -- what DroneLink and GroundLink do.
LinkError admit_and_accept(const std::vector<std::uint8_t>& p, const MessageAuthenticator& mac,
                           SenderTable& senders, const AdmissionPolicy& policy = at_drone()) {
  Header h;
  const LinkError e = admit(p.data(), p.size(), mac, senders, policy, h);
  if (e == LinkError::kOk && h.is_signed()) senders.accept(h.sender, h.counter);
  return e;
}

TEST(Authentication, SignedPacketsVerifyOnceAndTamperingIsCaught) {
  const XorMac mac(7), other(8);
  SenderTable senders;
  const auto p = signed_command(1, mac);
  Header h;
  ASSERT_EQ(parse_header(p.data(), p.size(), h), LinkError::kOk);
  ASSERT_TRUE(h.is_signed());
  EXPECT_EQ(h.counter, 1u);
  EXPECT_EQ(admit_and_accept(p, mac, senders), LinkError::kOk);
  EXPECT_EQ(admit_and_accept(p, mac, senders), LinkError::kReplayed);
  SenderTable fresh;
  EXPECT_EQ(admit_and_accept(p, other, fresh), LinkError::kBadSignature);  // wrong key
  for (std::size_t i = 0; i < p.size(); ++i) {  // a flipped bit anywhere breaks it
    auto q = p;
    q[i] ^= 0x10;
    Header hq;
    if (parse_header(q.data(), q.size(), hq) != LinkError::kOk) continue;  // caught earlier
    SenderTable sq;
    const LinkError e = admit_and_accept(q, mac, sq);
    EXPECT_TRUE(e == LinkError::kBadSignature || e == LinkError::kWrongDirection) << "byte " << i;
  }
  const std::uint8_t payload[6] = {};
  const auto unsigned_packet = packet(MessageType::kHeartbeat, payload, 6);
  EXPECT_EQ(admit_and_accept(unsigned_packet, mac, senders), LinkError::kUnsigned);
  AdmissionPolicy lax = at_drone();
  lax.require_signing = false;
  EXPECT_EQ(admit_and_accept(unsigned_packet, mac, senders, lax), LinkError::kOk);
}

// A counter the window already refuses is turned away before the MAC is computed (a flood of
// replays costs no HMAC each), and a forged packet, fresh counter or not, never moves the window.
TEST(Authentication, RefusedCountersCostNoMacAndForgeriesNeverMoveTheWindow) {
  CountingMac mac;
  SenderTable senders;
  const auto p = signed_command(1, mac.inner);
  ASSERT_EQ(admit_and_accept(p, mac, senders), LinkError::kOk);
  EXPECT_EQ(mac.calls, 1);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(admit_and_accept(p, mac, senders), LinkError::kReplayed);
  EXPECT_EQ(mac.calls, 1);  // no MAC for any of the hundred replays
  auto forged = signed_command(2, mac.inner);
  forged.back() ^= 0x01;
  EXPECT_EQ(admit_and_accept(forged, mac, senders), LinkError::kBadSignature);
  EXPECT_EQ(senders.check(kSender, 2), LinkError::kOk);  // counter 2 still unused: no move
}

// A drone datagram sent back to the drone, or a ground datagram to the ground, is refused from
// the header alone -- before the counter or the MAC -- and moves nothing.
TEST(Authentication, ReflectionsAreRefusedBeforeAnyWindowOrMac) {
  CountingMac mac;
  std::uint8_t hb[8];
  HeartbeatMessage drone_hb;
  const std::size_t n = encode(drone_hb, hb, sizeof hb);
  Header dh = testing::ground_header(MessageType::kHeartbeat, kDroneSender, kSession);
  dh.flags |= kFlagFromDrone;
  const auto from_drone = testing::datagram(dh, hb, n, 5, mac.inner);
  SenderTable drone_side, ground_side;
  EXPECT_EQ(admit_and_accept(from_drone, mac, drone_side), LinkError::kWrongDirection);
  const auto command = signed_command(5, mac.inner);
  AdmissionPolicy at_ground;
  at_ground.from_drone = true;
  EXPECT_EQ(admit_and_accept(command, mac, ground_side, at_ground), LinkError::kWrongDirection);
  EXPECT_EQ(mac.calls, 0);
  EXPECT_EQ(drone_side.find(kDroneSender), -1);
  EXPECT_EQ(ground_side.find(kSender), -1);
  // A "drone" datagram of a ground-only type is refused too.
  Header bogus = testing::ground_header(MessageType::kCommand, kDroneSender, kSession);
  bogus.flags |= kFlagFromDrone;
  std::uint8_t payload[kCommandPayloadSize] = {};
  EXPECT_EQ(admit_and_accept(testing::datagram(bogus, payload, sizeof payload, 6, mac.inner), mac,
                             ground_side, at_ground),
            LinkError::kUnknownType);
  // The drone's datagram is fine where it belongs.
  EXPECT_EQ(admit_and_accept(from_drone, mac, ground_side, at_ground), LinkError::kOk);
}

// An authentic datagram for another boot of the drone is refused and moves no window.
TEST(Authentication, ADatagramForAnotherSessionIsRefusedAfterTheMac) {
  const XorMac mac(7);
  SenderTable senders;
  EXPECT_EQ(admit_and_accept(signed_command(10, mac, kSender, kSession + 1), mac, senders),
            LinkError::kWrongSession);
  EXPECT_EQ(senders.find(kSender), -1);
  EXPECT_EQ(admit_and_accept(signed_command(10, mac, kSender, 0), mac, senders),
            LinkError::kWrongSession);
  EXPECT_EQ(admit_and_accept(signed_command(10, mac), mac, senders), LinkError::kOk);
}

TEST(SenderTable, EachSenderHasItsOwnWindow) {
  const XorMac mac(7);
  SenderTable senders;
  // A later sender counts from far higher (its clock started later): the first keeps its window.
  EXPECT_EQ(admit_and_accept(signed_command(1000, mac, 1), mac, senders), LinkError::kOk);
  EXPECT_EQ(admit_and_accept(signed_command(5'000'000, mac, 2), mac, senders), LinkError::kOk);
  EXPECT_EQ(admit_and_accept(signed_command(1001, mac, 1), mac, senders), LinkError::kOk);
  EXPECT_EQ(admit_and_accept(signed_command(1001, mac, 1), mac, senders), LinkError::kReplayed);
  EXPECT_EQ(admit_and_accept(signed_command(5'000'001, mac, 2), mac, senders), LinkError::kOk);
  EXPECT_EQ(senders.evictions(), 0u);
}

TEST(SenderTable, ANewSendersFirstCounterMustBeFresh) {
  SenderTable t;
  const std::uint64_t now = 1'700'000'000'000'000ull * 1024ull;  // a host counter of 2023
  t.accept(1, now);
  EXPECT_EQ(t.check(2, now - SenderTable::kFreshnessSpan), LinkError::kOk);
  EXPECT_EQ(t.check(2, now - SenderTable::kFreshnessSpan - 1), LinkError::kStale);
  EXPECT_EQ(t.check(2, now + 5), LinkError::kOk);
  EXPECT_EQ(t.check(2, 0), LinkError::kReplayed);
}

TEST(SenderTable, ANinthSenderEvictsTheLeastRecentlyHeardAndIsCounted) {
  SenderTable t;
  for (std::uint32_t s = 1; s <= SenderTable::kCapacity; ++s) t.accept(s, 100 + s);
  t.accept(1, 200);  // sender 1 heard again: sender 2 is now the least recent
  const SenderTable::Accepted a = t.accept(99, 300);
  EXPECT_TRUE(a.is_new);
  EXPECT_EQ(t.evictions(), 1u);
  EXPECT_EQ(t.find(2), -1);
  EXPECT_EQ(t.sender(a.slot), 99u);
  EXPECT_GE(t.find(1), 0);
  // Sender 2 comes back: a new window, but its old counter must still pass the freshness rule.
  EXPECT_EQ(t.check(2, 102), LinkError::kOk);  // within a minute of the newest (300)
  EXPECT_FALSE(t.accept(1, 0).is_new);  // unsigned (counter 0): keeps the slot, moves nothing
  EXPECT_EQ(t.check(1, 200), LinkError::kReplayed);
}

TEST(Authentication, ReplayWindowAcceptsReorderingButNotRepeatsOrOldPackets) {
  ReplayWindow w;
  for (std::uint64_t c : {5u, 3u, 4u, 10u, 6u}) {
    ASSERT_EQ(w.check(c), LinkError::kOk) << c;
    w.accept(c);
  }
  EXPECT_EQ(w.check(4), LinkError::kReplayed);
  EXPECT_EQ(w.check(10), LinkError::kReplayed);
  EXPECT_EQ(w.check(7), LinkError::kOk);  // late but within the window, never seen
  w.accept(100);
  EXPECT_EQ(w.check(36), LinkError::kStale);  // 64 behind the newest
  EXPECT_EQ(w.check(37), LinkError::kOk);
  EXPECT_EQ(w.check(0), LinkError::kReplayed);  // counters start at 1
  w.accept(1000000);                            // a jump clears the bitmap
  EXPECT_EQ(w.check(999999), LinkError::kOk);
}

TEST(Authentication, ErrorsHaveMessages) {
  for (int e = 0; e < kLinkErrorCount; ++e) EXPECT_STRNE(to_string(static_cast<LinkError>(e)), "?");
}

}  // namespace
}  // namespace swiftlet::link
