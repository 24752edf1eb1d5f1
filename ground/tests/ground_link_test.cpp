#include <gtest/gtest.h>

#include <string>

#include "swiftlet/ground/ground_link.h"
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
  PacketSealer sealer{mac, 0};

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
  EXPECT_EQ(g.poll(), 1);
  ASSERT_TRUE(g.has_telemetry());
  EXPECT_NEAR(g.telemetry().port.battery_v, 3.9f, 0.01f);
  EXPECT_EQ(g.stats().rejected, 1u);
  EXPECT_EQ(g.stats().by_reason[static_cast<std::size_t>(LinkError::kBadSignature)], 1u);
}

// A truncated name would ask for a different parameter (or none): refuse it, send nothing.
TEST(GroundLink, RefusesParameterNamesThatDoNotFit) {
  FakeUdp udp;
  const ToyMac mac(7);
  GroundLink g(udp, mac, kDrone, 0);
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
    g.poll();
  }
  EXPECT_EQ(g.stats().dropped, extra);
  EXPECT_EQ(g.take_status_texts().size(), GroundLink::kMaxBacklog);
  udp.inbox.push_back(drone.message(MessageType::kStatusText, text));
  g.poll();
  EXPECT_EQ(g.take_status_texts().size(), 1u);  // taking makes room again
}

}  // namespace
}  // namespace swiftlet::ground
