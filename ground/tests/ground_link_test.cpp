#include "swiftlet/ground/ground_link.h"

#include <string>

#include <gtest/gtest.h>

#include "swiftlet/testing/test_link.h"

namespace swiftlet::ground {
namespace {

using namespace swiftlet::link;
using testing::FakeUdp;
using testing::ToyMac;

const hal::Endpoint kDrone{0x7f000001, 14650};

// The drone's signed packets, as DroneLink would send them.
struct Drone {
  const MessageAuthenticator& mac;
  std::uint32_t session = 0x5E55A001u;
  PacketSealer sealer = sealed(mac, session);

  static PacketSealer sealed(const MessageAuthenticator& mac, std::uint32_t session) {
    PacketSealer s(mac, 0, kDroneSender, true);
    s.set_session(session);
    return s;
  }

  template <typename M>
  testing::Datagram message(MessageType type, const M& m) {
    std::uint8_t payload[kMaxPacket];
    const std::size_t n = encode(m, payload, sizeof payload);
    std::vector<std::uint8_t> p(kMaxPacket);
    p.resize(sealer.seal(type, payload, n, 0, p.data(), p.size()));
    return {kDrone, p};
  }
};

TEST(GroundLink, AcceptsTheDronesTelemetryAndCountsForgeries) {
  FakeUdp udp;
  const ToyMac mac(7), wrong(8);
  GroundLink g(udp, mac, kDrone, 0);
  Drone drone{mac}, impostor{wrong};
  TelemetryMessage t;
  t.port.battery_v = 3.9f;
  // The impostor first: with the same counter after the drone's it would be refused as
  // replayed before its tag is checked.
  udp.inbox.push_back(impostor.message(MessageType::kTelemetry, t));
  udp.inbox.push_back(drone.message(MessageType::kTelemetry, t));
  EXPECT_EQ(g.poll(0), 1);
  EXPECT_EQ(g.session(), drone.session);
  ASSERT_TRUE(g.has_telemetry());
  EXPECT_NEAR(g.telemetry().port.battery_v, 3.9f, 0.01f);
  EXPECT_EQ(g.stats().rejected, 1u);
  EXPECT_EQ(g.stats().by_reason[static_cast<std::size_t>(LinkError::kBadSignature)], 1u);
}

// The drone's answer to a hello: from then on the link has a session.
void connect(GroundLink& g, FakeUdp& udp, Drone& drone) {
  udp.inbox.push_back(drone.message(MessageType::kHeartbeat, HeartbeatMessage{}));
  g.poll(0);
  udp.sent.clear();
  ASSERT_TRUE(g.has_session());
}

// A truncated name would ask for a different parameter (or none): refuse it, send nothing.
TEST(GroundLink, RefusesParameterNamesThatDoNotFit) {
  FakeUdp udp;
  const ToyMac mac(7);
  GroundLink g(udp, mac, kDrone, 1);
  const std::string name(kMaxNameLength, 'a');
  EXPECT_FALSE(g.get_param(name.c_str(), 1));  // no session yet: nothing is sent
  EXPECT_EQ(g.stats().not_connected, 1u);
  Drone drone{mac};
  connect(g, udp, drone);
  const std::string longest(kMaxNameLength, 'a');
  EXPECT_TRUE(g.get_param(longest.c_str(), 1));
  EXPECT_TRUE(g.set_param(longest.c_str(), 1.0f, 1));
  EXPECT_EQ(udp.sent.size(), 2u);
  const std::string too_long = longest + "b";
  EXPECT_FALSE(g.get_param(too_long.c_str(), 1));
  EXPECT_FALSE(g.set_param(too_long.c_str(), 1.0f, 1));
  EXPECT_EQ(udp.sent.size(), 2u);
  EXPECT_EQ(g.stats().send_failures, 0u);
}

// A caller that never takes the status texts does not make the client grow without bound.
TEST(GroundLink, UntakenBacklogIsBoundedAndCounted) {
  FakeUdp udp;
  const ToyMac mac(7);
  GroundLink g(udp, mac, kDrone, 0);
  Drone drone{mac};
  StatusTextMessage text;
  text.text[0] = 'x';
  const std::size_t extra = 10;
  for (std::size_t i = 0; i < GroundLink::kMaxBacklog + extra; ++i) {
    udp.inbox.push_back(drone.message(MessageType::kStatusText, text));
    g.poll(0);
  }
  EXPECT_EQ(g.stats().dropped, extra);
  EXPECT_EQ(g.take_status_texts().size(), GroundLink::kMaxBacklog);
  udp.inbox.push_back(drone.message(MessageType::kStatusText, text));
  g.poll(0);
  EXPECT_EQ(g.take_status_texts().size(), 1u);  // taking makes room again
}

// First contact: a hello (session 0), the drone's answer, then a hello for its session at once
// -- and commands only from then on. A reboot (a new session) is met the same way.
TEST(GroundLink, LearnsTheDronesSessionAndSaysHelloAgainWhenItChanges) {
  FakeUdp udp;
  const ToyMac mac(7);
  GroundLink g(udp, mac, kDrone, 1000, 0x6A0D0001u);
  EXPECT_FALSE(g.has_session());
  EXPECT_FALSE(g.send_command(CommandMessage{}, 10));
  EXPECT_EQ(g.stats().not_connected, 1u);
  g.set_wants_video(true);
  ASSERT_TRUE(g.send_heartbeat(20));
  auto header_of = [](const testing::Datagram& d) {
    Header h;
    EXPECT_EQ(parse_header(d.bytes.data(), d.bytes.size(), h), LinkError::kOk);
    return h;
  };
  EXPECT_EQ(header_of(udp.sent.back()).session, 0u);
  EXPECT_EQ(header_of(udp.sent.back()).sender, 0x6A0D0001u);
  EXPECT_FALSE(header_of(udp.sent.back()).from_drone());
  HeartbeatMessage hb{testing::sent_payload<HeartbeatMessage>(udp.sent.back())};
  EXPECT_EQ(hb.state, kHeartbeatWantsVideo);
  Drone drone{mac};
  HeartbeatMessage answer;
  udp.inbox.push_back(drone.message(MessageType::kHeartbeat, answer));
  g.poll(0);
  EXPECT_EQ(g.session(), drone.session);
  ASSERT_EQ(udp.sent.size(), 2u);  // the hello for the session went out at once
  EXPECT_EQ(header_of(udp.sent.back()).session, drone.session);
  EXPECT_TRUE(g.send_command(CommandMessage{}, 30));
  EXPECT_EQ(header_of(udp.sent.back()).session, drone.session);

  Drone rebooted{mac, drone.session + 1, Drone::sealed(mac, drone.session + 1)};
  for (int i = 0; i < 10; ++i)
    rebooted.message(MessageType::kHeartbeat, answer);  // counters move on
  udp.inbox.push_back(rebooted.message(MessageType::kHeartbeat, answer));
  g.poll(0);
  EXPECT_EQ(g.session(), rebooted.session);
  EXPECT_EQ(g.stats().sessions, 2u);
  EXPECT_EQ(header_of(udp.sent.back()).session, rebooted.session);
}

// Datagrams that are not the drone's: a reflected ground datagram, or one claiming another
// sender, are refused and counted; the drone's telemetry still comes through.
TEST(GroundLink, RefusesReflectionsAndOtherSenders) {
  FakeUdp udp;
  const ToyMac mac(7);
  GroundLink g(udp, mac, kDrone, 1000);
  ASSERT_TRUE(g.send_heartbeat(1));
  udp.inbox.push_back({kDrone, udp.sent.back().bytes});  // our own hello, reflected
  PacketSealer not_the_drone(mac, 5000, 0x1234u, true);
  TelemetryMessage t;
  std::uint8_t payload[kMaxPacket];
  const std::size_t n = encode(t, payload, sizeof payload);
  std::vector<std::uint8_t> p(kMaxPacket);
  p.resize(not_the_drone.seal(MessageType::kTelemetry, payload, n, 0, p.data(), p.size()));
  udp.inbox.push_back({kDrone, p});
  Drone drone{mac};
  udp.inbox.push_back(drone.message(MessageType::kTelemetry, t));
  EXPECT_EQ(g.poll(0), 1);
  EXPECT_EQ(g.stats().by_reason[static_cast<std::size_t>(LinkError::kWrongDirection)], 1u);
  EXPECT_EQ(g.stats().by_reason[static_cast<std::size_t>(LinkError::kOutOfRange)], 1u);
  EXPECT_TRUE(g.has_telemetry());
}

}  // namespace
}  // namespace swiftlet::ground
