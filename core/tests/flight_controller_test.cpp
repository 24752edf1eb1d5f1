#include "swiftlet/flight/flight_controller.h"

#include <cmath>

#include <gtest/gtest.h>

#include "swiftlet/math/euler.h"
#include "swiftlet/testing/toy_rotor_plant.h"
#include "swiftlet/testing/truth_estimator.h"
#include "test_printers.h"

namespace swiftlet {
namespace {

using testing::ToyRotorPlant;
using testing::TruthEstimator;

constexpr std::uint64_t kTickUs = 2500;

// A FlightController flying the toy plant with a live link unless told otherwise.
struct Flight {
  TruthEstimator estimator;
  ToyRotorPlant plant;
  FlightController fc{estimator};
  PilotCommand cmd;
  std::uint64_t now = 1'000'000;
  bool link = true;
  MotorOutputs out;

  void tick(int n = 1) {
    for (int i = 0; i < n; ++i) {
      now += kTickUs;
      if (link) cmd.received_us = now;
      estimator.set_attitude(plant.attitude);
      out = fc.step(plant.sample(now), cmd, now);
      plant.step(out, 0.0025f);
    }
  }
  void seconds(float s) { tick(static_cast<int>(s * 400.0f)); }
  void arm() {
    seconds(1.1f);  // one loop-rate window so "loop at rate" is measured
    cmd.arm = true;
    tick();
  }
  float roll_deg() const { return rad_to_deg(euler_from_quaternion(plant.attitude).roll); }
  float pitch_deg() const { return rad_to_deg(euler_from_quaternion(plant.attitude).pitch); }
};

TEST(FlightController, MotorsStayStoppedWhileDisarmed) {
  Flight f;
  f.cmd.throttle = 0.8f;  // even with throttle up
  f.seconds(2.0f);
  EXPECT_EQ(f.fc.state(), FlightState::kDisarmed);
  EXPECT_EQ(f.out, MotorOutputs::stopped());
  EXPECT_EQ(f.fc.telemetry().arm_refusal, ArmRefusal::kThrottleNotLow);
}

TEST(FlightController, MotorTestSpinsOneMotorWhileDisarmedThenStops) {
  Flight f;
  f.seconds(0.5f);
  ParameterTable& p = f.fc.parameters();
  ASSERT_EQ(p.set("mot.test_throttle", 0.1f), ParamError::kOk);
  ASSERT_EQ(p.set("mot.test_time", 1.0f), ParamError::kOk);
  ASSERT_EQ(p.set("mot.test_motor", 2.0f), ParamError::kOk);
  f.tick();
  EXPECT_FLOAT_EQ(f.out.command[1], 0.1f);  // M2 only
  EXPECT_FLOAT_EQ(f.out.command[0] + f.out.command[2] + f.out.command[3], 0.0f);
  EXPECT_FLOAT_EQ(f.fc.telemetry().motors.command[1], 0.1f);  // the page sees it spin
  f.seconds(0.9f);
  EXPECT_FLOAT_EQ(f.out.command[1], 0.1f);
  f.seconds(0.2f);
  EXPECT_EQ(f.out, MotorOutputs::stopped());        // mot.test_time over
  EXPECT_EQ(p.get_int(ParamId::kMotTestMotor), 0);  // and the request cleared
  // Above the cap the command is clamped; a stale link stops the spin at once.
  ASSERT_EQ(p.set("mot.test_motor", 4.0f), ParamError::kOk);
  f.tick();
  EXPECT_FLOAT_EQ(f.out.command[3], 0.1f);
  f.link = false;
  f.seconds(0.6f);
  EXPECT_EQ(f.out, MotorOutputs::stopped());
  EXPECT_EQ(p.get_int(ParamId::kMotTestMotor), 0);
}

TEST(FlightController, MotorTestNeverWhileArmedNorFromStoredValues) {
  {
    FlightController fc;  // a table restored with mot.test_motor set must not spin at power-on
    fc.parameters().set("mot.test_motor", 1.0f);
    PilotCommand cmd;
    cmd.received_us = 1'000'000;
    ImuSample imu;
    imu.healthy = true;
    imu.accel_m_s2 = {0.0f, 0.0f, -kGravity};
    MotorOutputs out;
    for (int i = 0; i < 10; ++i) {
      imu.timestamp_us = cmd.received_us = 1'000'000 + 2500u * static_cast<unsigned>(i);
      out = fc.step(imu, cmd, imu.timestamp_us);
    }
    EXPECT_EQ(out, MotorOutputs::stopped());
    EXPECT_EQ(fc.parameters().get_int(ParamId::kMotTestMotor), 0);
  }
  Flight f;
  f.arm();
  ASSERT_EQ(f.fc.state(), FlightState::kArmed);
  f.fc.parameters().set("mot.test_motor", 1.0f);
  f.cmd.throttle = 0.0f;
  f.tick(10);
  EXPECT_LT(f.out.command[0], 0.2f);  // armed idle from the mixer, not a test spin
  f.cmd.arm = false;
  f.tick();
  EXPECT_EQ(f.fc.state(), FlightState::kDisarmed);
  f.tick(4);
  EXPECT_EQ(f.out, MotorOutputs::stopped());  // the request made while armed does not start later
}

TEST(FlightController, ArmingWaitsForAMeasuredLoopRate) {
  Flight f;
  f.cmd.arm = true;
  f.tick(10);
  EXPECT_EQ(f.fc.state(), FlightState::kDisarmed);
  EXPECT_EQ(f.fc.telemetry().arm_refusal, ArmRefusal::kLoopRateLow);
}

TEST(FlightController, ArmedAtZeroThrottleIdlesTheMotors) {
  Flight f;
  f.arm();
  ASSERT_EQ(f.fc.state(), FlightState::kArmed);
  for (float c : f.out.command) EXPECT_NEAR(c, 0.05f, 1e-3f);  // mix.idle
}

TEST(FlightController, LevelsFromATiltAndHoldsASetpoint) {
  Flight f;
  f.plant.attitude = quaternion_from_euler({deg_to_rad(12.0f), deg_to_rad(-8.0f), 0.0f});
  f.arm();
  f.cmd.throttle = 0.5f;
  f.seconds(2.0f);
  EXPECT_NEAR(f.roll_deg(), 0.0f, 0.5f);
  EXPECT_NEAR(f.pitch_deg(), 0.0f, 0.5f);
  f.cmd.roll = 0.5f;  // half stick = 15 deg
  f.seconds(2.0f);
  EXPECT_NEAR(f.roll_deg(), 15.0f, 0.5f);
}

class EveryLaw : public ::testing::TestWithParam<int> {};

// Classical, hybrid and Betaflight-style laws, cascade and single loop, float and fixed point:
// each configuration must recover from a disturbance on the toy plant.
TEST_P(EveryLaw, RecoversFromAnImpulse) {
  const int law = GetParam() % 3, structure = (GetParam() / 3) % 2, fixed = GetParam() / 6;
  Flight f;
  ParameterTable& p = f.fc.parameters();
  ASSERT_EQ(p.set(ParamId::kCtlLaw, static_cast<float>(law)), ParamError::kOk);
  ASSERT_EQ(p.set(ParamId::kCtlStructure, static_cast<float>(structure)), ParamError::kOk);
  ASSERT_EQ(p.set(ParamId::kCtlFixedPoint, static_cast<float>(fixed)), ParamError::kOk);
  f.arm();
  f.cmd.throttle = 0.5f;
  f.seconds(1.0f);
  f.plant.disturbance = {300.0f, -200.0f, 0.0f};  // rad/s^2 for 50 ms
  f.seconds(0.05f);
  f.plant.disturbance = {};
  float peak = 0.0f;
  for (int i = 0; i < 400; ++i) {
    f.tick();
    peak = std::max(peak, std::fabs(f.roll_deg()));
  }
  EXPECT_GT(peak, 1.0f);  // the impulse did something
  f.seconds(2.0f);
  EXPECT_NEAR(f.roll_deg(), 0.0f, 1.0f) << "law " << law << " structure " << structure;
  EXPECT_NEAR(f.pitch_deg(), 0.0f, 1.0f);
}

INSTANTIATE_TEST_SUITE_P(LawsStructuresScalars, EveryLaw, ::testing::Range(0, 12));

TEST(FlightController, LinkLossLevelsDescendsAndDisarms) {
  Flight f;
  f.arm();
  f.cmd.throttle = 0.5f;
  f.cmd.roll = 0.3f;
  f.seconds(3.0f);
  ASSERT_GT(f.roll_deg(), 5.0f);
  f.link = false;
  f.seconds(0.6f);
  EXPECT_EQ(f.fc.state(), FlightState::kFailsafe);
  f.seconds(0.5f);
  EXPECT_NEAR(f.roll_deg(), 0.0f, 1.0f);  // levelled although the stale command says roll
  f.seconds(5.0f);  // descending: the toy plant reads 1 g, still, but no touchdown yet
  EXPECT_EQ(f.fc.state(), FlightState::kFailsafe);
  f.plant.load_factor = 1.8f;  // touchdown
  f.seconds(0.02f);
  f.plant.load_factor = 1.0f;
  f.seconds(1.0f);
  EXPECT_EQ(f.fc.state(), FlightState::kDisarmed);
  EXPECT_EQ(f.fc.telemetry().last_disarm, DisarmReason::kLanded);
  EXPECT_EQ(f.out, MotorOutputs::stopped());
}

TEST(FlightController, KillStopsMotorsImmediately) {
  Flight f;
  f.arm();
  f.cmd.throttle = 0.6f;
  f.seconds(1.0f);
  f.cmd.kill = true;
  f.tick();
  EXPECT_EQ(f.out, MotorOutputs::stopped());
  EXPECT_EQ(f.fc.telemetry().last_disarm, DisarmReason::kKill);
}

TEST(FlightController, ParameterChangesApplyInFlight) {
  Flight f;
  f.arm();
  ASSERT_EQ(f.fc.parameters().set("mix.idle", 0.1f), ParamError::kOk);
  f.tick();
  for (float c : f.out.command) EXPECT_NEAR(c, 0.1f, 1e-3f);
  EXPECT_EQ(f.fc.telemetry().param_version, f.fc.parameters().version());
}

TEST(FlightController, UnhealthyImuSamplesAreCountedAndSkipTheEstimator) {
  TruthEstimator est;
  FlightController fc(est);
  ImuSample bad;
  bad.healthy = false;
  PilotCommand cmd;
  fc.step(bad, cmd, 1000);
  fc.step(bad, cmd, 3500);
  EXPECT_EQ(fc.telemetry().imu_errors, 2u);
  EXPECT_EQ(est.updates(), 0);
}

TEST(FlightController, TelemetryDescribesTheTick) {
  Flight f;
  f.arm();
  f.cmd.throttle = 0.5f;
  f.cmd.yaw = 0.5f;
  f.cmd.sequence = 77;
  f.seconds(0.5f);
  const FlightTelemetry& t = f.fc.telemetry();
  EXPECT_EQ(t.state, FlightState::kArmed);
  EXPECT_TRUE(t.link_fresh);
  EXPECT_EQ(t.command_sequence, 77u);
  EXPECT_FLOAT_EQ(t.target.yaw_rate, 90.0f);  // half of ctl.max_yaw_rate
  EXPECT_NEAR(t.loop.rate_hz, 400.0f, 0.5f);
  EXPECT_EQ(t.motors, f.out);
  EXPECT_GT(t.tick, 600u);
}

}  // namespace
}  // namespace swiftlet
