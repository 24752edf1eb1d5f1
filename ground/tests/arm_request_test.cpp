// ArmRequest: a one-shot arm or disarm answered from the drone's telemetry, and the switch that
// follows the drone so that arming again is always a fresh rising edge.
#include "swiftlet/ground/arm_request.h"

#include <gtest/gtest.h>

namespace swiftlet::ground {
namespace {

FlightTelemetry in(FlightState s, ArmRefusal r = ArmRefusal::kNone) {
  FlightTelemetry f;
  f.state = s;
  f.arm_refusal = r;
  return f;
}

TEST(ArmRequest, ArmIsAnsweredWhenTheDroneArms) {
  ArmRequest a("MANUAL_CONTROL being sent");
  EXPECT_FALSE(a.request(true, 1000));
  EXPECT_TRUE(a.on());
  EXPECT_TRUE(a.pending_arm());
  EXPECT_FALSE(a.update(in(FlightState::kDisarmed), 20'000));  // not yet
  const auto o = a.update(in(FlightState::kArmed), 40'000);
  ASSERT_TRUE(o);
  EXPECT_TRUE(o->ok);
  EXPECT_TRUE(o->arming);
  EXPECT_EQ(o->text, "ARMED");
  EXPECT_TRUE(a.on());
  EXPECT_FALSE(a.pending());
}

TEST(ArmRequest, ARefusalIsBelievedOnlyAfterItHasSettled) {
  ArmRequest a("MANUAL_CONTROL being sent");
  a.request(true, 0);
  // The refusal from before the request (the switch was off: "no link") is not the answer.
  EXPECT_FALSE(a.update(in(FlightState::kDisarmed, ArmRefusal::kNoLink), 100'000));
  const auto o = a.update(in(FlightState::kDisarmed, ArmRefusal::kThrottleNotLow),
                          ArmRequest::kRefusalSettleUs + 1);
  ASSERT_TRUE(o);
  EXPECT_FALSE(o->ok);
  EXPECT_EQ(o->text, "arming refused: throttle not low");
  EXPECT_FALSE(a.on()) << "released, so the next arm is a rising edge";
}

TEST(ArmRequest, NoAnswerFromTheDroneTimesOutWithTheHint) {
  ArmRequest a("the Joy deadman held");
  a.request(true, 0);
  EXPECT_FALSE(a.update(in(FlightState::kDisarmed), ArmRequest::kAnswerUs));
  const auto o = a.update(in(FlightState::kDisarmed), ArmRequest::kAnswerUs + 1);
  ASSERT_TRUE(o);
  EXPECT_FALSE(o->ok);
  EXPECT_NE(o->text.find("the Joy deadman held"), std::string::npos) << o->text;
  EXPECT_FALSE(a.on());
}

TEST(ArmRequest, DisarmAndSupersede) {
  ArmRequest a("x");
  a.request(true, 0);
  const auto superseded = a.request(false, 10);
  ASSERT_TRUE(superseded);
  EXPECT_TRUE(superseded->arming);
  EXPECT_FALSE(superseded->ok);
  EXPECT_FALSE(a.on());
  EXPECT_FALSE(a.update(in(FlightState::kArmed), 20));
  const auto o = a.update(in(FlightState::kArmed), ArmRequest::kAnswerUs + 11);
  ASSERT_TRUE(o);
  EXPECT_FALSE(o->ok);
  EXPECT_EQ(o->text, "still ARMED (disarming needs x, or a kill)");
  a.request(false, 2'000'000);
  const auto d = a.update(in(FlightState::kDisarmed), 2'020'000);
  ASSERT_TRUE(d);
  EXPECT_TRUE(d->ok);
  EXPECT_EQ(d->text, "DISARMED");
}

TEST(ArmRequest, TheSwitchFollowsTheDroneDisarmingByItself) {
  ArmRequest a("x");
  a.request(true, 0);
  a.update(in(FlightState::kArmed), 10);
  a.update(in(FlightState::kFailsafe), 20);
  EXPECT_TRUE(a.on());
  a.update(in(FlightState::kDisarmed), 30);  // landed after the failsafe
  EXPECT_FALSE(a.on());
}

TEST(ArmRequest, CancelAnswersThePendingRequest) {
  ArmRequest a("x");
  EXPECT_FALSE(a.cancel("kill"));
  a.request(true, 0);
  const auto o = a.cancel("kill sent");
  ASSERT_TRUE(o);
  EXPECT_EQ(o->text, "kill sent");
  EXPECT_FALSE(a.on());
  EXPECT_FALSE(a.pending());
}

}  // namespace
}  // namespace swiftlet::ground
