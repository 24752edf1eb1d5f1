#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "swiftlet/link/authenticator.h"
#include "swiftlet/link/protocol.h"
#include "swiftlet/testing/test_link.h"

namespace swiftlet::link {
namespace {

std::vector<std::uint8_t> packet(MessageType type, const std::uint8_t* payload, std::size_t n,
                                 bool signed_packet = false) {
  std::vector<std::uint8_t> p(kMaxPacket);
  const std::size_t size = frame(type, 7, 123456, payload, n, signed_packet, p.data(), p.size());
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
  EXPECT_FALSE(h.is_signed());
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
  EXPECT_EQ(parse_header(good.data(), 15, h), LinkError::kTooShort);
  EXPECT_EQ(parse_header(good.data(), good.size() - 1, h), LinkError::kTooShort);
  auto longer = good;
  longer.push_back(0);
  EXPECT_EQ(parse_header(longer.data(), longer.size(), h), LinkError::kTooLong);
  std::vector<std::uint8_t> huge(kMaxPacket + 1);
  EXPECT_EQ(parse_header(huge.data(), huge.size(), h), LinkError::kTooLong);
  EXPECT_EQ(with(0, 'X'), LinkError::kBadMagic);
  EXPECT_EQ(with(2, kVersion + 1), LinkError::kBadVersion);
  EXPECT_EQ(with(2, 1), LinkError::kBadVersion);  // version 1 telemetry had no height: refused, not misread
  EXPECT_EQ(with(3, 0), LinkError::kUnknownType);
  EXPECT_EQ(with(3, 200), LinkError::kUnknownType);
  EXPECT_EQ(with(3, 9), LinkError::kOk);  // video chunk (its payload: video_chunk.h)
  EXPECT_EQ(with(3, 10), LinkError::kUnknownType);
  EXPECT_EQ(with(4, 0x80), LinkError::kBadFlags);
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
  f.target.roll = 12.5f;
  f.throttle = 0.55f;
  f.axes[1].p = 0.0123f;
  f.axes[1].output = -0.4567f;
  f.axes[0].selective_factor = 0.63f;
  f.motors.command = {0.1f, 0.5f, 0.75f, 1.0f};
  f.loop.rate_hz = 399.8f;
  f.loop.jitter_p99_us = 42;
  f.loop.overruns = 3;
  m.port.battery_v = 3.912f;
  m.port.height_m = -1.23f;
  m.link.rejected = 17;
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
  EXPECT_NEAR(d.flight.attitude.y, f.attitude.y, 1.0f / 32767.0f);
  EXPECT_NEAR(d.flight.rate_dps[0], -123.4f, 0.05f);
  EXPECT_NEAR(d.flight.target.roll, 12.5f, 0.05f);
  EXPECT_NEAR(d.flight.axes[1].p, 0.0123f, 1e-4f);
  EXPECT_NEAR(d.flight.axes[1].output, -0.4567f, 1e-4f);
  EXPECT_NEAR(d.flight.axes[0].selective_factor, 0.63f, 1e-4f);
  EXPECT_NEAR(d.flight.motors.command[2], 0.75f, 1e-4f);
  EXPECT_NEAR(d.flight.loop.rate_hz, 399.8f, 0.05f);
  EXPECT_EQ(d.flight.loop.jitter_p99_us, 42u);
  EXPECT_EQ(d.flight.loop.overruns, 3u);
  EXPECT_NEAR(d.port.battery_v, 3.912f, 1e-3f);
  EXPECT_NEAR(d.port.height_m, -1.23f, 0.005f);
  EXPECT_EQ(d.link.rejected, 17u);
  m.port.height_m = std::numeric_limits<float>::quiet_NaN();  // no height sensor
  TelemetryMessage none;
  ASSERT_EQ(decode(buf, encode(m, buf, sizeof buf), none), LinkError::kOk);
  EXPECT_FALSE(none.has_height());
  EXPECT_TRUE(d.has_height());
  buf[4] = 9;  // state out of range
  EXPECT_EQ(decode(buf, n, d), LinkError::kOutOfRange);
  EXPECT_EQ(decode(buf, n - 1, d), LinkError::kBadLength);
}

using XorMac = testing::ToyMac;

std::vector<std::uint8_t> signed_command(std::uint64_t counter, const MessageAuthenticator& mac) {
  std::uint8_t payload[kCommandPayloadSize];
  encode(CommandMessage{}, payload, sizeof payload);
  std::vector<std::uint8_t> p(kMaxPacket);
  const std::size_t n = frame(MessageType::kCommand, 1, 2, payload, sizeof payload, true, p.data(), p.size());
  p.resize(sign(p.data(), n, counter, mac));
  return p;
}

TEST(Authentication, SignedPacketsVerifyOnceAndTamperingIsCaught) {
  const XorMac mac(7), other(8);
  ReplayWindow w;
  const auto p = signed_command(1, mac);
  Header h;
  ASSERT_EQ(parse_header(p.data(), p.size(), h), LinkError::kOk);
  ASSERT_TRUE(h.is_signed());
  EXPECT_EQ(verify(p.data(), p.size(), h, mac, w), LinkError::kOk);
  EXPECT_EQ(verify(p.data(), p.size(), h, mac, w), LinkError::kReplayed);
  ReplayWindow fresh;
  EXPECT_EQ(verify(p.data(), p.size(), h, other, fresh), LinkError::kBadSignature);  // wrong key
  for (std::size_t i = 0; i < p.size(); ++i) {  // a flipped bit anywhere breaks it
    auto q = p;
    q[i] ^= 0x10;
    Header hq;
    if (parse_header(q.data(), q.size(), hq) != LinkError::kOk) continue;  // caught earlier
    ReplayWindow wq;
    EXPECT_EQ(verify(q.data(), q.size(), hq, mac, wq), LinkError::kBadSignature) << "byte " << i;
  }
  const std::uint8_t payload[6] = {};
  const auto unsigned_packet = packet(MessageType::kHeartbeat, payload, 6);
  Header hu;
  ASSERT_EQ(parse_header(unsigned_packet.data(), unsigned_packet.size(), hu), LinkError::kOk);
  EXPECT_EQ(verify(unsigned_packet.data(), unsigned_packet.size(), hu, mac, w), LinkError::kUnsigned);
}

// A counter the window already refuses is turned away before the MAC is computed (a flood of
// replays costs no HMAC each), and a forged packet, fresh counter or not, never moves the window.
TEST(Authentication, RefusedCountersCostNoMacAndForgeriesNeverMoveTheWindow) {
  struct CountingMac final : MessageAuthenticator {
    XorMac inner{7};
    mutable int calls = 0;
    void tag(const std::uint8_t* data, std::size_t size, std::uint8_t out[kTagSize]) const override {
      ++calls;
      inner.tag(data, size, out);
    }
  } mac;
  ReplayWindow w;
  const auto p = signed_command(1, mac.inner);
  Header h;
  ASSERT_EQ(parse_header(p.data(), p.size(), h), LinkError::kOk);
  ASSERT_EQ(verify(p.data(), p.size(), h, mac, w), LinkError::kOk);
  EXPECT_EQ(mac.calls, 1);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(verify(p.data(), p.size(), h, mac, w), LinkError::kReplayed);
  EXPECT_EQ(mac.calls, 1);  // no MAC for any of the hundred replays
  auto forged = signed_command(2, mac.inner);
  forged.back() ^= 0x01;
  Header hf;
  ASSERT_EQ(parse_header(forged.data(), forged.size(), hf), LinkError::kOk);
  const std::uint64_t before = w.highest();
  EXPECT_EQ(verify(forged.data(), forged.size(), hf, mac, w), LinkError::kBadSignature);
  EXPECT_EQ(w.highest(), before);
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
  w.accept(1000000);  // a jump clears the bitmap
  EXPECT_EQ(w.check(999999), LinkError::kOk);
}

TEST(Authentication, ErrorsHaveMessages) {
  for (int e = 0; e < kLinkErrorCount; ++e) EXPECT_STRNE(to_string(static_cast<LinkError>(e)), "?");
}

}  // namespace
}  // namespace swiftlet::link
