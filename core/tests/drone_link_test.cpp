#include "swiftlet/link/drone_link.h"

#include <algorithm>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "swiftlet/link/byte_io.h"
#include "swiftlet/link/sender_table.h"
#include "swiftlet/testing/drone_parameters.h"
#include "swiftlet/testing/test_link.h"

namespace swiftlet::link {
namespace {

using testing::Datagram;
using testing::FakeUdp;
using testing::ToyMac;

const hal::Endpoint kGround{0x7f000001, 40000};
constexpr std::uint32_t kSession = 0x5E55A001u;  // the Rig drone's boot session

// A ground program's packets: its sender id, counters, and the session it believes in.
struct Ground {
  const MessageAuthenticator& mac;
  std::uint32_t sender = 0x6A0D0001u;
  std::uint64_t counter = 0;
  std::uint32_t session = kSession;
  std::uint32_t sequence = 0;

  std::vector<std::uint8_t> packet(MessageType type, const std::uint8_t* payload, std::size_t n,
                                   bool sign_it = true) {
    Header h = testing::ground_header(type, sender, session, sign_it);
    h.sequence = ++sequence;
    return testing::datagram(h, payload, n, sign_it ? ++counter : 0, mac);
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
  std::vector<std::uint8_t> heartbeat(bool wants_video = false) {
    HeartbeatMessage hb;
    hb.role = 1;
    hb.state = wants_video ? kHeartbeatWantsVideo : 0;
    return message(MessageType::kHeartbeat, hb);
  }
};

DroneLinkSettings with_session(DroneLinkSettings s = {}) {
  s.session = kSession;
  return s;
}

// What a ground program makes of the drone's datagrams: their headers, verified in order.
struct Received {
  Header header;
  const std::uint8_t* payload;
  hal::Endpoint to;
};
std::vector<Received> verified(const std::vector<Datagram>& sent, const MessageAuthenticator& mac) {
  std::vector<Received> out;
  AdmissionPolicy at_ground;
  at_ground.from_drone = true;
  for (const Datagram& d : sent) {
    Header h;
    // One signed datagram may go to several ground programs: each verifies it once.
    SenderTable fresh;
    const LinkError e = admit(d.bytes.data(), d.bytes.size(), mac, fresh, at_ground, h);
    EXPECT_EQ(e, LinkError::kOk);
    EXPECT_EQ(h.session, kSession);
    EXPECT_EQ(h.sender, kDroneSender);
    if (e == LinkError::kOk) out.push_back({h, d.bytes.data() + kHeaderSize, d.peer});
  }
  return out;
}

std::vector<std::string> texts_to(const std::vector<Datagram>& sent, const hal::Endpoint& to) {
  std::vector<std::string> out;
  for (const Datagram& d : sent) {
    Header h;
    if (!(d.peer == to) || parse_header(d.bytes.data(), d.bytes.size(), h) != LinkError::kOk)
      continue;
    if (h.type != MessageType::kStatusText) continue;
    StatusTextMessage m;
    EXPECT_EQ(decode(d.bytes.data() + kHeaderSize, h.payload_length, m), LinkError::kOk);
    out.emplace_back(m.text);
  }
  return out;
}

struct Rig {
  ToyMac mac{9};
  FakeUdp udp;
  TripleBuffer<PilotCommand> commands;
  TripleBuffer<FlightTelemetry> telemetry;
  ParamRequestQueue requests;
  ParamReplyQueue replies;
  swiftlet::testing::DroneParameters drone_params{requests, replies};
  ParameterTable& params = drone_params.table;
  DroneLink link;
  Ground ground{mac};

  explicit Rig(DroneLinkSettings s = with_session())
      : link(udp, mac, commands, telemetry, requests, replies, s) {}
  void deliver(const std::vector<std::uint8_t>& bytes, hal::Endpoint from = kGround) {
    udp.inbox.push_back({from, bytes});
  }
  void serve_until_quiet(std::uint64_t now) {
    for (int i = 0; i < 200; ++i) {
      link.poll(now);
      drone_params.serve();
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
  EXPECT_EQ(r.link.live_peers(), 1);
  EXPECT_FALSE(r.link.video_destination().valid());  // its heartbeat has not asked for video
  r.deliver(r.ground.heartbeat(true));
  r.link.poll(5'010'000);
  EXPECT_EQ(r.link.video_destination(), kGround);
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
  r.deliver(r.ground.command(CommandMessage{}, false));         // unsigned
  r.deliver({0x53, 0x57, 1});                                   // truncated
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
  DroneLinkSettings open = with_session();
  open.require_signing = false;
  Rig r(open);
  r.deliver(r.ground.command(CommandMessage{}, false));
  r.link.poll(1000);
  EXPECT_EQ(r.link.stats().received, 1u);
  EXPECT_EQ(r.link.live_peers(), 0);  // telemetry still goes only to a proven key holder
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
  for (const Received& d : verified(r.udp.sent, r.mac)) {
    const Header& h = d.header;
    if (h.type != MessageType::kTelemetry) continue;
    EXPECT_LE(kHeaderSize + h.payload_length + kAuthSize, kMaxTelemetryPacket);
    EXPECT_EQ(d.to, kGround);
    TelemetryMessage m;
    ASSERT_EQ(decode(d.payload, h.payload_length, m), LinkError::kOk);
    EXPECT_TRUE(m.link.has_pilot);
    EXPECT_EQ(m.link.pilot, r.ground.sender);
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
  ASSERT_EQ(texts.size(), 4u);
  EXPECT_EQ(texts[0], "pilot: ground 6a0d0001 has control");
  EXPECT_EQ(texts[1], "DISARMED");
  EXPECT_EQ(texts[2], "arming refused: tilted too far");
  EXPECT_EQ(texts[3], "ARMED");
  EXPECT_EQ(heartbeats, 4);  // at 0, 1, 2 and 3 s
}

TEST(DroneLink, NoTelemetryBeforeAnAuthenticatedPeerUnlessAGroundIsConfigured) {
  Rig r;
  for (std::uint64_t t = 0; t < 200'000; t += 1000) r.link.poll(t);
  EXPECT_TRUE(r.udp.sent.empty());
  DroneLinkSettings fixed = with_session();
  fixed.ground = kGround;
  Rig r2(fixed);
  for (std::uint64_t t = 0; t < 200'000; t += 1000) r2.link.poll(t);
  std::size_t telemetry = 0;
  for (const Datagram& d : r2.udp.sent)
    telemetry += d.bytes[3] == static_cast<std::uint8_t>(MessageType::kTelemetry);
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
  DroneLinkSettings s = with_session();
  s.counter_start = std::uint64_t{5} << 40;
  s.ground = kGround;
  Rig r(s);
  r.link.poll(0);
  ASSERT_GE(r.udp.sent.size(), 1u);
  const auto& b = r.udp.sent[0].bytes;
  ByteReader counter(b.data() + b.size() - kAuthSize, 8);
  EXPECT_EQ(counter.u64(), (std::uint64_t{5} << 40) + 1);
}

// The bug of issue 14: a ground program started later (a higher counter base) froze the first
// one out, because one window served every sender.
TEST(DroneLink, TwoGroundProgramsEachKeepTheirWindowAndBothGetTelemetry) {
  Rig r;
  const hal::Endpoint cli{0x7f000001, 40001};
  Ground page{r.mac, 0x0A0A0A0Au, 1000};
  Ground status{r.mac, 0x0B0B0B0Bu, 1'000'000'000};
  r.deliver(page.heartbeat(true));
  r.link.poll(1000);
  r.deliver(status.heartbeat(), cli);
  r.link.poll(2000);
  for (int i = 0; i < 10; ++i) r.deliver(page.command(CommandMessage{}));
  r.link.poll(30'000);
  EXPECT_EQ(r.link.stats().rejected, 0u);
  EXPECT_EQ(r.link.stats().received, 12u);
  EXPECT_EQ(r.link.live_peers(), 2);
  EXPECT_EQ(r.link.video_destination(), kGround);  // the CLI did not ask for the video
  int to_page = 0, to_cli = 0;
  for (const Received& d : verified(r.udp.sent, r.mac)) {
    if (d.header.type != MessageType::kTelemetry) continue;
    to_page += d.to == kGround ? 1 : 0;
    to_cli += d.to == cli ? 1 : 0;
  }
  EXPECT_GE(to_cli, 1);
  EXPECT_EQ(to_page, to_cli + 1);  // the first went out before the CLI said hello
  EXPECT_EQ(r.link.stats().telemetry_sent, static_cast<std::uint32_t>(to_page + to_cli));
  // Three seconds without a word from the CLI: it is no longer sent telemetry.
  r.udp.sent.clear();
  for (std::uint64_t t = 40'000; t < 3'200'000; t += 20'000) {
    r.deliver(page.command(CommandMessage{}));
    r.link.poll(t);
  }
  EXPECT_EQ(r.link.live_peers(), 1);
  EXPECT_EQ(r.udp.sent.back().peer, kGround);
}

TEST(DroneLink, OnlyThePilotFliesAnotherIsToldWhyAndTakesOverAfterTheTimeout) {
  Rig r;
  const hal::Endpoint other_at{0x7f000001, 40001};
  Ground pilot{r.mac, 0x0A0A0A0Au, 1000};
  Ground other{r.mac, 0x0B0B0B0Bu, 5000};
  CommandMessage mine, theirs;
  mine.throttle = 0.3f;
  theirs.throttle = 0.9f;
  PilotCommand p;
  for (std::uint64_t t = 0; t <= 400'000; t += 20'000) {
    r.deliver(pilot.command(mine));
    r.deliver(other.command(theirs), other_at);
    r.link.poll(t);
    ASSERT_TRUE(r.commands.read(p));
    EXPECT_NEAR(p.throttle, 0.3f, 1e-4f) << t;
  }
  EXPECT_EQ(r.link.stats().commands_not_pilot, 21u);
  EXPECT_EQ(r.link.stats().pilot_changes, 1u);
  const auto told = texts_to(r.udp.sent, other_at);
  auto refusal = [](const std::string& t) {
    return t.rfind("not the pilot: ground 0a0a0a0a is flying", 0) == 0;
  };
  EXPECT_EQ(std::count_if(told.begin(), told.end(), refusal),
            1);                                         // once per second, not per command
  EXPECT_FALSE(texts_to(r.udp.sent, kGround).empty());  // the pilot hears its own texts
  for (const std::string& t : texts_to(r.udp.sent, kGround)) EXPECT_FALSE(refusal(t)) << t;
  // The pilot stops (deadman released): after fs.timeout (0.5 s) the other program flies.
  std::uint64_t t = 420'000;
  for (; t < 400'000 + 500'000; t += 20'000) {
    r.deliver(other.command(theirs), other_at);
    r.link.poll(t);
    // Nothing new reaches the control task: the pilot's last command ages into the failsafe.
    EXPECT_FALSE(r.commands.read(p)) << t;
  }
  r.deliver(other.command(theirs), other_at);
  r.link.poll(t + 20'000);
  ASSERT_TRUE(r.commands.read(p));
  EXPECT_NEAR(p.throttle, 0.9f, 1e-4f);
  EXPECT_EQ(r.link.stats().pilot_changes, 2u);
  const auto all = texts_to(r.udp.sent, kGround);
  EXPECT_EQ(all.back(), "pilot: ground 0b0b0b0b has control");
}

TEST(DroneLink, AKillFromAnyGroundProgramIsObeyedAndNotOverwrittenByThePilot) {
  Rig r;
  const hal::Endpoint other_at{0x7f000001, 40001};
  Ground pilot{r.mac, 0x0A0A0A0Au, 1000};
  Ground bystander{r.mac, 0x0B0B0B0Bu, 5000};
  CommandMessage flying;
  flying.throttle = 0.5f;
  flying.arm = true;
  r.deliver(pilot.command(flying));
  r.link.poll(0);
  CommandMessage kill;
  kill.kill = true;
  r.deliver(bystander.command(kill), other_at);
  r.deliver(pilot.command(flying));  // in the same poll: latest-wins must not lose the kill
  r.link.poll(10'000);
  PilotCommand p;
  ASSERT_TRUE(r.commands.read(p));
  EXPECT_TRUE(p.kill);
  EXPECT_EQ(r.link.stats().commands_not_pilot, 0u);
  r.deliver(pilot.command(flying));
  r.link.poll(100'000);  // the kill is held 50 ms, then the pilot's sticks are its own again
  ASSERT_TRUE(r.commands.read(p));
  EXPECT_FALSE(p.kill);
}

// Reflection: the drone's own datagrams sent back to it are refused and counted, and the
// pilot's next command still flies.
TEST(DroneLink, ReflectedDroneDatagramsAreRefusedAndMoveNothing) {
  Rig r;
  r.deliver(r.ground.heartbeat());
  FlightTelemetry f;
  r.telemetry.write(f);
  r.link.poll(0);
  ASSERT_FALSE(r.udp.sent.empty());
  const std::vector<Datagram> own = r.udp.sent;
  for (const Datagram& d : own) r.deliver(d.bytes);
  r.link.poll(1000);
  EXPECT_EQ(r.link.stats().by_reason[static_cast<std::size_t>(LinkError::kWrongDirection)],
            own.size());
  EXPECT_EQ(r.link.stats().rejected, own.size());
  r.deliver(r.ground.command(CommandMessage{}));
  r.link.poll(2000);
  EXPECT_EQ(r.link.stats().received, 2u);
  EXPECT_EQ(r.link.stats().rejected, own.size());
}

// Replay after a reboot: commands captured while the drone ran one session are refused by the
// next boot (another session), every one counted, none reaches the control task.
TEST(DroneLink, CommandsRecordedBeforeARebootAreRefusedAfterIt) {
  Rig before;
  std::vector<std::vector<std::uint8_t>> captured;
  CommandMessage c;
  c.arm = true;
  for (int i = 0; i < 20; ++i) captured.push_back(before.ground.command(c));
  for (const auto& d : captured) before.deliver(d);
  before.link.poll(1000);
  ASSERT_EQ(before.link.stats().received, 20u);

  DroneLinkSettings next_boot = with_session();
  next_boot.session = kSession + 1;
  Rig after(next_boot);
  for (const auto& d : captured) after.deliver(d);
  after.link.poll(1000);
  PilotCommand p;
  EXPECT_FALSE(after.commands.read(p));
  EXPECT_EQ(after.link.stats().received, 0u);
  EXPECT_EQ(after.link.stats().by_reason[static_cast<std::size_t>(LinkError::kWrongSession)], 20u);
  EXPECT_EQ(after.link.live_peers(), 0);  // a replay earns no telemetry
  // A few heartbeats answer them (at most 4 per 100 ms): they announce the new session.
  EXPECT_EQ(after.link.stats().session_answers, 4u);
  ASSERT_EQ(after.udp.sent.size(), 4u);
  Header h;
  ASSERT_EQ(parse_header(after.udp.sent[0].bytes.data(), after.udp.sent[0].bytes.size(), h),
            LinkError::kOk);
  EXPECT_EQ(h.type, MessageType::kHeartbeat);
  EXPECT_EQ(h.session, kSession + 1);
}

TEST(DroneLink, AHelloBeforeTheSessionIsKnownIsAnsweredWithTheSession) {
  Rig r;
  Ground newcomer{r.mac, 0x0C0C0C0Cu, 77, 0};  // session 0: has not heard this drone yet
  r.deliver(newcomer.heartbeat());
  r.link.poll(1000);
  EXPECT_EQ(r.link.stats().hellos, 1u);
  EXPECT_EQ(r.link.stats().rejected, 0u);  // a hello is part of the protocol, not an error
  const auto answers = verified(r.udp.sent, r.mac);
  ASSERT_EQ(answers.size(), 1u);
  EXPECT_EQ(answers[0].header.session, kSession);
  newcomer.session = answers[0].header.session;
  r.deliver(newcomer.heartbeat());
  r.link.poll(2000);
  EXPECT_EQ(r.link.stats().received, 1u);
  EXPECT_EQ(r.link.live_peers(), 1);
}

TEST(DroneLink, ANinthGroundProgramEvictsTheLeastRecentlyHeard) {
  Rig r;
  std::vector<Ground> programs;
  for (std::uint32_t i = 0; i < 9; ++i)
    programs.push_back(Ground{r.mac, 0x100u + i, 1000u * (i + 1)});
  for (std::uint32_t i = 0; i < 9; ++i) {
    r.deliver(programs[i].heartbeat(),
              hal::Endpoint{0x7f000001, static_cast<std::uint16_t>(41000 + i)});
    r.link.poll(1000 + i);
  }
  EXPECT_EQ(r.link.stats().sender_evictions, 1u);
  EXPECT_EQ(r.link.live_peers(), SenderTable::kCapacity);
  EXPECT_EQ(r.link.stats().rejected, 0u);
}

}  // namespace
}  // namespace swiftlet::link
