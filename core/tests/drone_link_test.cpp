#include <gtest/gtest.h>

#include <cstring>

#include "swiftlet/link/drone_link.h"
#include "swiftlet/testing/test_link.h"

namespace swiftlet::link {
namespace {

using testing::Datagram;
using testing::FakeUdp;
using testing::ToyMac;

const hal::Endpoint kGround{0x7f000001, 40000};

// A ground station's packets.
struct Ground {
  const MessageAuthenticator& mac;
  std::uint64_t counter = 0;
  std::uint32_t sequence = 0;

  std::vector<std::uint8_t> packet(MessageType type, const std::uint8_t* payload, std::size_t n,
                                   bool sign_it = true) {
    std::vector<std::uint8_t> p(kMaxPacket);
    const std::size_t size = frame(type, ++sequence, 0, payload, n, sign_it, p.data(), p.size());
    p.resize(sign_it ? sign(p.data(), size, ++counter, mac) : size);
    return p;
  }
  std::vector<std::uint8_t> command(const CommandMessage& c, bool sign_it = true) {
    std::uint8_t payload[kCommandPayloadSize];
    encode(c, payload, sizeof payload);
    return packet(MessageType::kCommand, payload, sizeof payload, sign_it);
  }
  template <typename M>
  std::vector<std::uint8_t> message(MessageType type, const M& m) {
    std::uint8_t payload[128];
    const std::size_t n = encode(m, payload, sizeof payload);
    return packet(type, payload, n);
  }
};

struct Rig {
  ToyMac mac{9};
  FakeUdp udp;
  TripleBuffer<PilotCommand> commands;
  TripleBuffer<FlightTelemetry> telemetry;
  ParamRequestQueue requests;
  ParamReplyQueue replies;
  ParameterTable params;
  DroneLink link;
  Ground ground{mac};

  explicit Rig(DroneLinkSettings s = {}) : link(udp, mac, commands, telemetry, requests, replies, s) {}
  void deliver(const std::vector<std::uint8_t>& bytes, hal::Endpoint from = kGround) {
    udp.inbox.push_back({from, bytes});
  }
  void serve_until_quiet(std::uint64_t now) {
    for (int i = 0; i < 200; ++i) {
      link.poll(now);
      serve_parameters(requests, replies, params);
    }
    link.poll(now);
  }
  std::vector<ParamValueMessage> param_replies() {
    std::vector<ParamValueMessage> out;
    for (const Datagram& d : udp.sent) {
      Header h;
      if (parse_header(d.bytes.data(), d.bytes.size(), h) != LinkError::kOk) continue;
      if (h.type != MessageType::kParamValue) continue;
      ParamValueMessage v;
      EXPECT_EQ(decode(d.bytes.data() + kHeaderSize, h.payload_length, v), LinkError::kOk);
      out.push_back(v);
    }
    return out;
  }
};

TEST(DroneLink, SignedCommandReachesTheControlTaskStampedWithItsArrival) {
  Rig r;
  CommandMessage c;
  c.throttle = 0.4f;
  c.arm = true;
  r.deliver(r.ground.command(c));
  r.link.poll(5'000'000);
  PilotCommand p;
  ASSERT_TRUE(r.commands.read(p));
  EXPECT_NEAR(p.throttle, 0.4f, 1e-4f);
  EXPECT_TRUE(p.arm);
  EXPECT_EQ(p.received_us, 5'000'000u);
  EXPECT_EQ(p.sequence, 1u);
  EXPECT_EQ(r.link.stats().received, 1u);
  EXPECT_EQ(r.link.peer(), kGround);
}

TEST(DroneLink, EveryBadPacketIsDroppedAndCountedByReason) {
  Rig r;
  const auto good = r.ground.command(CommandMessage{});
  r.deliver({});  // empty: counted, and the drain goes on to the next
  r.deliver(good);
  r.deliver(good);  // replayed
  auto flipped = r.ground.command(CommandMessage{});
  flipped[kHeaderSize + 2] ^= 0x01;
  r.deliver(flipped);
  r.deliver(r.ground.command(CommandMessage{}, false));  // unsigned
  r.deliver({0x53, 0x57, 1});                             // truncated
  r.deliver(std::vector<std::uint8_t>(kMaxPacket + 50, 0xAA));  // oversized
  const ToyMac other_key(10);
  Ground intruder{other_key};
  r.deliver(intruder.command(CommandMessage{}));
  std::vector<std::uint8_t> garbage(40);
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<std::uint8_t>(i * 37);
  r.deliver(garbage);
  r.link.poll(1000);
  const DroneLinkStats& s = r.link.stats();
  EXPECT_EQ(s.received, 1u);
  EXPECT_EQ(s.rejected, 8u);
  auto count = [&](LinkError e) { return s.by_reason[static_cast<std::size_t>(e)]; };
  // The intruder's first counter is one the window has seen: refused before its MAC is even
  // computed (cheap first), so it counts as replayed, not as a bad signature.
  EXPECT_EQ(count(LinkError::kReplayed), 2u);
  EXPECT_EQ(count(LinkError::kBadSignature), 1u);
  EXPECT_EQ(count(LinkError::kUnsigned), 1u);
  EXPECT_EQ(count(LinkError::kTooShort), 2u);
  EXPECT_EQ(count(LinkError::kTooLong), 1u);
  EXPECT_EQ(count(LinkError::kBadMagic), 1u);
}

TEST(DroneLink, UnsignedCommandsAreAcceptedOnlyWhenSigningIsOff) {
  DroneLinkSettings open;
  open.require_signing = false;
  Rig r(open);
  r.deliver(r.ground.command(CommandMessage{}, false));
  r.link.poll(1000);
  EXPECT_EQ(r.link.stats().received, 1u);
  EXPECT_FALSE(r.link.peer().valid());  // telemetry still goes only to a proven key holder
}

TEST(DroneLink, TelemetryGoesOutAtItsRateSignedAndDecodable) {
  Rig r;
  r.deliver(r.ground.command(CommandMessage{}));
  FlightTelemetry f;
  f.tick = 77;
  f.state = FlightState::kArmed;
  r.telemetry.write(f);
  for (std::uint64_t t = 0; t < 1'000'000; t += 1000) r.link.poll(t, {3.9f});  // 1 s at 1 kHz
  std::size_t telemetry = 0;
  ToyMac mac(9);
  ReplayWindow w;
  for (const Datagram& d : r.udp.sent) {
    Header h;
    ASSERT_EQ(parse_header(d.bytes.data(), d.bytes.size(), h), LinkError::kOk);
    ASSERT_EQ(verify(d.bytes.data(), d.bytes.size(), h, mac, w), LinkError::kOk);
    if (h.type != MessageType::kTelemetry) continue;
    EXPECT_LE(d.bytes.size(), kMaxTelemetryPacket);
    EXPECT_EQ(d.peer, kGround);
    TelemetryMessage m;
    ASSERT_EQ(decode(d.bytes.data() + kHeaderSize, h.payload_length, m), LinkError::kOk);
    EXPECT_EQ(m.flight.tick, 77u);
    EXPECT_NEAR(m.port.battery_v, 3.9f, 1e-3f);
    EXPECT_FALSE(m.has_height());
    ++telemetry;
  }
  EXPECT_EQ(telemetry, 50u);  // 50 Hz default
  EXPECT_EQ(r.link.stats().telemetry_sent, 50u);
}

TEST(DroneLink, StateChangesAndRefusalsAreToldInWordsAndHeartbeatsComeEachSecond) {
  Rig r;
  r.deliver(r.ground.command(CommandMessage{}));
  FlightTelemetry f;
  r.telemetry.write(f);
  r.link.poll(0);
  f.arm_refusal = ArmRefusal::kTiltTooHigh;
  r.telemetry.write(f);
  r.link.poll(100'000);
  f.state = FlightState::kArmed;
  f.arm_refusal = ArmRefusal::kNone;
  r.telemetry.write(f);
  for (std::uint64_t t = 200'000; t <= 3'000'000; t += 20'000) r.link.poll(t);
  std::vector<std::string> texts;
  int heartbeats = 0;
  for (const Datagram& d : r.udp.sent) {
    Header h;
    ASSERT_EQ(parse_header(d.bytes.data(), d.bytes.size(), h), LinkError::kOk);
    if (h.type == MessageType::kHeartbeat) ++heartbeats;
    if (h.type != MessageType::kStatusText) continue;
    StatusTextMessage m;
    ASSERT_EQ(decode(d.bytes.data() + kHeaderSize, h.payload_length, m), LinkError::kOk);
    texts.emplace_back(m.text);
  }
  ASSERT_EQ(texts.size(), 3u);
  EXPECT_EQ(texts[0], "DISARMED");
  EXPECT_EQ(texts[1], "arming refused: tilted too far");
  EXPECT_EQ(texts[2], "ARMED");
  EXPECT_EQ(heartbeats, 4);  // at 0, 1, 2 and 3 s
}

TEST(DroneLink, NoTelemetryBeforeAnAuthenticatedPeerUnlessAGroundIsConfigured) {
  Rig r;
  for (std::uint64_t t = 0; t < 200'000; t += 1000) r.link.poll(t);
  EXPECT_TRUE(r.udp.sent.empty());
  DroneLinkSettings fixed;
  fixed.ground = kGround;
  Rig r2(fixed);
  for (std::uint64_t t = 0; t < 200'000; t += 1000) r2.link.poll(t);
  std::size_t telemetry = 0;
  for (const Datagram& d : r2.udp.sent) telemetry += d.bytes[3] == static_cast<std::uint8_t>(MessageType::kTelemetry);
  EXPECT_EQ(telemetry, 10u);
}

TEST(DroneLink, ParametersAreSetAndReadThroughTheControlTask) {
  Rig r;
  ParamSetMessage set;
  std::strcpy(set.name, "ang.roll.kp");
  set.value = 4.5f;
  r.deliver(r.ground.message(MessageType::kParamSet, set));
  std::strcpy(set.name, "mix.idle");
  set.value = 0.9f;  // out of range: refused, value unchanged
  r.deliver(r.ground.message(MessageType::kParamSet, set));
  ParamGetMessage get;
  std::strcpy(get.name, "no.such");
  r.deliver(r.ground.message(MessageType::kParamGet, get));
  r.serve_until_quiet(1000);
  EXPECT_FLOAT_EQ(r.params.get(ParamId::kAngRollKp), 4.5f);
  const auto replies = r.param_replies();
  ASSERT_EQ(replies.size(), 3u);
  EXPECT_STREQ(replies[0].name, "ang.roll.kp");
  EXPECT_FLOAT_EQ(replies[0].value, 4.5f);
  EXPECT_EQ(replies[0].result, ParamError::kOk);
  EXPECT_EQ(replies[1].result, ParamError::kOutOfRange);
  EXPECT_FLOAT_EQ(replies[1].value, 0.05f);
  EXPECT_EQ(replies[2].index, 0xFFFF);
  EXPECT_EQ(replies[2].result, ParamError::kUnknownName);
}

TEST(DroneLink, ParamListAnswersEveryParameterOnceThroughTheBoundedQueues) {
  Rig r;
  r.deliver(r.ground.packet(MessageType::kParamList, nullptr, 0));
  r.serve_until_quiet(1000);
  const auto replies = r.param_replies();
  ASSERT_EQ(replies.size(), static_cast<std::size_t>(kParamCount));
  for (int i = 0; i < kParamCount; ++i) {
    EXPECT_EQ(replies[static_cast<std::size_t>(i)].index, i);
    EXPECT_STREQ(replies[static_cast<std::size_t>(i)].name, param_def(i).name);
  }
}

TEST(DroneLink, SigningCountersContinueFromTheConfiguredStart) {
  DroneLinkSettings s;
  s.counter_start = std::uint64_t{5} << 40;
  s.ground = kGround;
  Rig r(s);
  r.link.poll(0);
  ASSERT_GE(r.udp.sent.size(), 1u);
  const auto& b = r.udp.sent[0].bytes;
  ByteReader counter(b.data() + b.size() - kAuthSize, 8);
  EXPECT_EQ(counter.u64(), (std::uint64_t{5} << 40) + 1);
}

}  // namespace
}  // namespace swiftlet::link
