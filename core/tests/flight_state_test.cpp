#include "swiftlet/flight/flight_state.h"

#include <gtest/gtest.h>

#include "test_printers.h"

namespace swiftlet {
namespace {

constexpr std::uint64_t kTick = 2500;  // us, 400 Hz

// Drives the state machine tick by tick with a healthy vehicle and a live link unless told.
struct Harness {
  FlightStateMachine fsm;
  FlightStateInputs in;
  std::uint64_t now = 1'000'000;
  bool link = true;

  Harness() {
    fsm.configure(FlightStateSettings{});
    in.imu_healthy = true;
    in.estimator_ready = true;
    in.loop_rate_ok = true;
    in.accel_g = 1.0f;
  }
  void tick(int n = 1) {
    for (int i = 0; i < n; ++i) {
      now += kTick;
      in.now_us = now;
      if (link) in.command.received_us = now;
      fsm.update(in);
    }
  }
  void seconds(float s) { tick(static_cast<int>(s * 400.0f)); }
  void arm() {
    in.command.arm = false;
    tick();
    in.command.arm = true;
    tick();
  }
};

TEST(FlightState, StartsDisarmedWithoutLink) {
  FlightStateMachine fsm;
  EXPECT_EQ(fsm.state(), FlightState::kDisarmed);
  EXPECT_EQ(fsm.arm_refusal(), ArmRefusal::kNoLink);
}

TEST(FlightState, ArmsOnRisingEdgeWhenAllChecksPass) {
  Harness h;
  h.arm();
  EXPECT_EQ(h.fsm.state(), FlightState::kArmed);
  EXPECT_EQ(h.fsm.arm_count(), 1u);
}

TEST(FlightState, ArmFlagHeldSincePowerOnDoesNotArm) {
  Harness h;
  h.in.command.arm = true;
  h.tick(10);
  EXPECT_EQ(h.fsm.state(), FlightState::kDisarmed);
  EXPECT_EQ(h.fsm.arm_refusal(), ArmRefusal::kArmNotReleased);
}

struct RefusalCase {
  const char* name;
  void (*spoil)(Harness&);
  ArmRefusal expected;
  friend void PrintTo(const RefusalCase& c, std::ostream* os) { *os << c.name; }
};

class ArmRefusals : public ::testing::TestWithParam<RefusalCase> {};

TEST_P(ArmRefusals, RefusesWithTheReasonAndNeedsARelease) {
  Harness h;
  GetParam().spoil(h);
  h.arm();
  EXPECT_EQ(h.fsm.state(), FlightState::kDisarmed);
  EXPECT_EQ(h.fsm.arm_refusal(), GetParam().expected);
  // Fix the cause while arm stays held: still no arming (a refused attempt never turns into a
  // later, unexpected arm); it asks for a release.
  h = Harness{};
  GetParam().spoil(h);
  h.arm();
  h.in = Harness{}.in;
  h.in.command.arm = true;
  h.tick();
  EXPECT_EQ(h.fsm.state(), FlightState::kDisarmed);
  EXPECT_EQ(h.fsm.arm_refusal(), ArmRefusal::kArmNotReleased);
  h.arm();
  EXPECT_EQ(h.fsm.state(), FlightState::kArmed);
}

INSTANTIATE_TEST_SUITE_P(
    EveryCheck, ArmRefusals,
    ::testing::Values(
        RefusalCase{"throttle", [](Harness& h) { h.in.command.throttle = 0.2f; },
                    ArmRefusal::kThrottleNotLow},
        RefusalCase{"tilt", [](Harness& h) { h.in.tilt_deg = 25.0f; }, ArmRefusal::kTiltTooHigh},
        RefusalCase{"imu", [](Harness& h) { h.in.imu_healthy = false; }, ArmRefusal::kImuUnhealthy},
        RefusalCase{"estimator", [](Harness& h) { h.in.estimator_ready = false; },
                    ArmRefusal::kEstimatorNotReady},
        RefusalCase{"loop", [](Harness& h) { h.in.loop_rate_ok = false; },
                    ArmRefusal::kLoopRateLow}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(FlightState, NoLinkRefusesArming) {
  Harness h;
  h.link = false;
  h.in.command.received_us = 0;
  h.arm();
  EXPECT_EQ(h.fsm.state(), FlightState::kDisarmed);
  EXPECT_EQ(h.fsm.arm_refusal(), ArmRefusal::kNoLink);
}

TEST(FlightState, TiltJustBelowLimitArms) {
  Harness h;
  h.in.tilt_deg = 24.9f;
  h.arm();
  EXPECT_EQ(h.fsm.state(), FlightState::kArmed);
}

TEST(FlightState, ReleasingArmDisarms) {
  Harness h;
  h.arm();
  h.in.command.arm = false;
  h.tick();
  EXPECT_EQ(h.fsm.state(), FlightState::kDisarmed);
  EXPECT_EQ(h.fsm.last_disarm(), DisarmReason::kCommand);
}

TEST(FlightState, KillDisarmsAtOnceAndRequiresRelease) {
  Harness h;
  h.arm();
  h.in.command.kill = true;
  h.tick();
  EXPECT_EQ(h.fsm.state(), FlightState::kDisarmed);
  EXPECT_EQ(h.fsm.last_disarm(), DisarmReason::kKill);
  h.in.command.kill = false;  // arm still held
  h.tick(5);
  EXPECT_EQ(h.fsm.state(), FlightState::kDisarmed);
}

TEST(FlightState, KillWorksEvenFromAStaleCommand) {
  Harness h;
  h.arm();
  h.link = false;
  h.in.command.kill = true;
  h.seconds(1.0f);
  EXPECT_EQ(h.fsm.state(), FlightState::kDisarmed);
  EXPECT_EQ(h.fsm.last_disarm(), DisarmReason::kKill);
}

TEST(FlightState, CommandTimeoutEntersFailsafeAfterHalfASecond) {
  Harness h;
  h.arm();
  h.link = false;
  h.seconds(0.49f);
  EXPECT_EQ(h.fsm.state(), FlightState::kArmed);
  h.seconds(0.02f);
  EXPECT_EQ(h.fsm.state(), FlightState::kFailsafe);
  EXPECT_EQ(h.fsm.failsafe_phase(), FailsafePhase::kHold);
  EXPECT_EQ(h.fsm.failsafe_count(), 1u);
}

TEST(FlightState, FailsafeHoldsLearntHoverThenDescendsAndLandsDisarmed) {
  Harness h;
  h.arm();
  h.in.command.throttle = 0.55f;  // flying at 0.55 for 5 s: the hover estimate learns it
  h.seconds(5.0f);
  EXPECT_NEAR(h.fsm.hover_throttle_estimate(), 0.55f, 0.01f);
  h.link = false;
  h.seconds(0.6f);
  ASSERT_EQ(h.fsm.state(), FlightState::kFailsafe);
  EXPECT_NEAR(h.fsm.failsafe_throttle(), 0.55f, 0.01f);
  h.in.accel_g = 0.7f;  // descending: well below 1 g, so not landed
  h.seconds(1.0f);      // hold time 1 s
  EXPECT_EQ(h.fsm.failsafe_phase(), FailsafePhase::kDescend);
  const float t0 = h.fsm.failsafe_throttle();
  h.seconds(1.0f);
  EXPECT_NEAR(t0 - h.fsm.failsafe_throttle(), 0.1f, 0.01f);  // fs.descent_rate 0.1 / s
  EXPECT_EQ(h.fsm.state(), FlightState::kFailsafe);
  h.in.accel_g = 1.0f;  // at terminal speed: 1 g, still, thrust below hover — but in the air
  h.seconds(2.0f);
  EXPECT_EQ(h.fsm.state(), FlightState::kFailsafe);
  h.in.accel_g = 1.8f;  // touchdown
  h.tick(8);
  h.in.accel_g = 1.0f;  // on the ground
  h.seconds(0.4f);
  EXPECT_EQ(h.fsm.state(), FlightState::kFailsafe);  // still for 0.5 s first
  h.seconds(0.2f);
  EXPECT_EQ(h.fsm.state(), FlightState::kDisarmed);
  EXPECT_EQ(h.fsm.last_disarm(), DisarmReason::kLanded);
}

TEST(FlightState, TouchdownDuringTheHoldDoesNotCountLater) {
  Harness h;
  h.arm();
  h.in.command.throttle = 0.55f;
  h.seconds(5.0f);
  h.link = false;
  h.seconds(0.6f);
  h.in.accel_g = 1.8f;  // a gust while the throttle is still at hover: not a touchdown
  h.tick(8);
  h.in.accel_g = 1.0f;
  h.seconds(4.0f);  // descending at terminal speed
  EXPECT_EQ(h.fsm.state(), FlightState::kFailsafe);
}

TEST(FlightState, NotLandedWhileRotating) {
  Harness h;
  h.arm();
  h.link = false;
  h.in.gyro_dps = 40.0f;  // tumbling or still flying: never "landed"
  h.seconds(10.0f);
  EXPECT_EQ(h.fsm.state(), FlightState::kFailsafe);
}

TEST(FlightState, FailsafeDisarmsAfterMaxTime) {
  Harness h;
  h.arm();
  h.link = false;
  h.in.accel_g = 0.8f;  // never looks landed
  h.seconds(20.4f);     // 0.5 s timeout + 20 s max
  EXPECT_EQ(h.fsm.state(), FlightState::kFailsafe);
  h.seconds(0.2f);
  EXPECT_EQ(h.fsm.state(), FlightState::kDisarmed);
  EXPECT_EQ(h.fsm.last_disarm(), DisarmReason::kFailsafeTimeout);
}

TEST(FlightState, LinkBackDuringHoldRecoversAfterRecoveryTime) {
  Harness h;
  h.arm();
  h.link = false;
  h.seconds(0.6f);
  ASSERT_EQ(h.fsm.state(), FlightState::kFailsafe);
  h.link = true;
  h.seconds(0.3f);
  EXPECT_EQ(h.fsm.state(), FlightState::kFailsafe);  // not yet 0.5 s of fresh commands
  h.seconds(0.3f);
  EXPECT_EQ(h.fsm.state(), FlightState::kArmed);
}

TEST(FlightState, NoRecoveryOnceDescending) {
  Harness h;
  h.arm();
  h.link = false;
  h.in.accel_g = 0.7f;
  h.seconds(2.0f);
  ASSERT_EQ(h.fsm.failsafe_phase(), FailsafePhase::kDescend);
  h.link = true;
  h.seconds(1.0f);
  EXPECT_EQ(h.fsm.state(), FlightState::kFailsafe);
}

TEST(FlightState, PilotCanDisarmDuringFailsafe) {
  Harness h;
  h.arm();
  h.link = false;
  h.seconds(0.6f);
  h.link = true;
  h.in.command.arm = false;
  h.tick();
  EXPECT_EQ(h.fsm.state(), FlightState::kDisarmed);
  EXPECT_EQ(h.fsm.last_disarm(), DisarmReason::kCommand);
}

TEST(FlightState, HoverFallsBackToParameterWhenNotLearnt) {
  Harness h;
  h.arm();
  h.link = false;
  h.seconds(0.6f);
  EXPECT_FLOAT_EQ(h.fsm.failsafe_throttle(), FlightStateSettings{}.hover_throttle);
}

TEST(FlightState, DisarmedAfterFailsafeNeedsArmRelease) {
  Harness h;
  h.arm();
  h.link = false;
  h.in.accel_g = 1.0f;
  h.seconds(3.0f);
  h.in.accel_g = 1.8f;  // touchdown
  h.tick(8);
  h.in.accel_g = 1.0f;
  h.seconds(2.0f);
  ASSERT_EQ(h.fsm.state(), FlightState::kDisarmed);
  h.link = true;  // link back, arm still held
  h.tick(10);
  EXPECT_EQ(h.fsm.state(), FlightState::kDisarmed);
  EXPECT_EQ(h.fsm.arm_refusal(), ArmRefusal::kArmNotReleased);
}

}  // namespace
}  // namespace swiftlet
