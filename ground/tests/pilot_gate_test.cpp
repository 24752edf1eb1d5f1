// PilotGate: what reaches the drone from the pages, and when nothing does (so its failsafe acts).
#include "swiftlet/ground/pilot_gate.h"

#include <cmath>

#include <gtest/gtest.h>

namespace swiftlet::ground {
namespace {

PilotInput flying(float throttle = 0.6f) {
  PilotInput in;
  in.throttle = throttle;
  in.roll = 0.1f;
  in.arm = true;
  in.deadman = true;
  return in;
}

TEST(PilotGate, SendsNothingBeforeAnyPage) {
  PilotGate g;
  EXPECT_FALSE(g.command(1000).has_value());
  EXPECT_EQ(g.stats().withheld, 1u);
}

TEST(PilotGate, FlownWhileDeadmanHeldAndFresh) {
  PilotGate g;
  ASSERT_EQ(g.on_input(1, flying(), 1'000'000), InputResult::kAccepted);
  const auto c = g.command(1'100'000);
  ASSERT_TRUE(c.has_value());
  EXPECT_FLOAT_EQ(c->throttle, 0.6f);
  EXPECT_FLOAT_EQ(c->roll, 0.1f);
  EXPECT_TRUE(c->arm);
  EXPECT_FALSE(c->kill);
  EXPECT_TRUE(g.live(1'100'000));
}

TEST(PilotGate, StaleInputStopsSending) {
  PilotGate g;
  g.on_input(1, flying(), 1'000'000);
  EXPECT_TRUE(g.command(1'250'000).has_value());
  EXPECT_FALSE(g.command(1'250'001).has_value());  // page frozen: the drone's failsafe acts
  EXPECT_FALSE(g.live(1'250'001));
}

TEST(PilotGate, DeadmanReleasedWhileArmedStopsSending) {
  PilotGate g;
  g.on_input(1, flying(), 1'000'000);
  PilotInput released = flying();
  released.deadman = false;
  ASSERT_EQ(g.on_input(1, released, 1'010'000), InputResult::kAccepted);
  EXPECT_FALSE(g.command(1'020'000).has_value());
}

TEST(PilotGate, DisarmNeedsNoDeadman) {
  PilotGate g;
  g.on_input(1, flying(), 1'000'000);
  PilotInput disarm = flying();
  disarm.deadman = false;
  disarm.arm = false;
  g.on_input(1, disarm, 1'010'000);
  const auto c = g.command(1'020'000);
  ASSERT_TRUE(c.has_value());
  EXPECT_FALSE(c->arm);
  EXPECT_FLOAT_EQ(c->throttle, 0.0f);  // sticks are not passed on without the deadman
  EXPECT_FLOAT_EQ(c->roll, 0.0f);
}

TEST(PilotGate, DisconnectOfThePilotStopsSending) {
  PilotGate g;
  g.on_input(7, flying(), 1'000'000);
  g.on_disconnect(8);  // someone else
  EXPECT_TRUE(g.command(1'010'000).has_value());
  g.on_disconnect(7);
  EXPECT_FALSE(g.command(1'010'001).has_value());
  EXPECT_EQ(g.pilot(), kNoClient);
}

TEST(PilotGate, OnePilotAtATime) {
  PilotGate g;
  g.on_input(1, flying(0.6f), 1'000'000);
  PilotInput other = flying(0.1f);
  EXPECT_EQ(g.on_input(2, other, 1'010'000), InputResult::kNotPilot);
  other.arm = false;
  other.deadman = false;  // an idle page must not disarm the flying one
  EXPECT_EQ(g.on_input(2, other, 1'010'000), InputResult::kNotPilot);
  EXPECT_FLOAT_EQ(g.command(1'020'000)->throttle, 0.6f);
  EXPECT_EQ(g.stats().not_pilot, 2u);
}

TEST(PilotGate, IdlePageNeverTakesTheControls) {
  PilotGate g;
  PilotInput idle;
  EXPECT_EQ(g.on_input(3, idle, 1'000'000), InputResult::kNotPilot);
  EXPECT_FALSE(g.command(1'010'000).has_value());
}

TEST(PilotGate, APageHoldingItsDeadmanTakesOverFromOneThatIsNot) {
  PilotGate g;
  g.on_input(1, flying(), 1'000'000);
  EXPECT_EQ(g.on_input(2, flying(), 1'100'000), InputResult::kNotPilot);  // 1 is live
  PilotInput released = flying();
  released.deadman = false;
  g.on_input(1, released, 1'120'000);
  EXPECT_EQ(g.on_input(2, flying(0.3f), 1'140'000), InputResult::kAccepted);
  EXPECT_EQ(g.pilot(), 2u);
  EXPECT_EQ(g.on_input(1, released, 1'160'000), InputResult::kNotPilot);
  EXPECT_FLOAT_EQ(g.command(1'170'000)->throttle, 0.3f);
}

TEST(PilotGate, FrozenPilotCanBeRelieved) {
  PilotGate g;
  g.on_input(1, flying(), 1'000'000);
  EXPECT_EQ(g.on_input(2, flying(), 1'250'001), InputResult::kAccepted);  // 1 went stale
}

TEST(PilotGate, KillFromAnyPageWinsForItsHoldTime) {
  PilotGate g;
  g.on_input(1, flying(), 1'000'000);
  g.on_kill(2, 1'000'000);
  for (std::uint64_t t = 1'000'000; t < 1'500'000; t += 20'000) {
    g.on_input(1, flying(), t);
    const auto c = g.command(t);
    ASSERT_TRUE(c.has_value());
    EXPECT_TRUE(c->kill);
    EXPECT_FLOAT_EQ(c->throttle, 0.0f);
  }
  g.on_input(1, flying(), 1'500'000);
  EXPECT_FALSE(g.command(1'500'000)->kill);  // after the hold, the pilot's command (the drone
                                             // itself refuses to re-arm until arm is released)
}

TEST(PilotGate, RefusesValuesOutOfRange) {
  PilotGate g;
  for (const auto bad : {1.5f, -0.1f, NAN, INFINITY}) {
    PilotInput in = flying();
    in.throttle = bad;
    EXPECT_EQ(g.on_input(1, in, 1'000'000), InputResult::kBadValue);
  }
  PilotInput in = flying();
  in.yaw = -1.01f;
  EXPECT_EQ(g.on_input(1, in, 1'000'000), InputResult::kBadValue);
  EXPECT_EQ(g.pilot(), kNoClient);
  EXPECT_EQ(g.stats().bad_value, 5u);
}

}  // namespace
}  // namespace swiftlet::ground
