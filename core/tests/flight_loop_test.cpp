#include "swiftlet/flight/flight_loop.h"

#include <gtest/gtest.h>

#include "swiftlet/math/angle.h"
#include "swiftlet/testing/truth_estimator.h"
#include "test_printers.h"

namespace swiftlet {
namespace {

struct FakeClock final : hal::Clock {
  std::uint64_t t = 1000;
  std::uint64_t now_us() const override { return t; }
};

struct FakeImu final : hal::Imu {
  FakeClock* clock = nullptr;
  bool fail = false;
  int reads = 0;
  bool read(ImuSample& out) override {
    ++reads;
    if (fail) return false;
    out = {};
    out.timestamp_us = clock->t;
    out.accel_m_s2 = {0, 0, -kGravity};
    out.healthy = true;
    return true;
  }
};

struct FakeMotors final : hal::Motors {
  MotorOutputs last;
  int writes = 0;
  void write(const MotorOutputs& o) override {
    last = o;
    ++writes;
  }
};

struct Rig {
  FakeClock clock;
  FakeImu imu;
  FakeMotors motors;
  testing::TruthEstimator estimator;
  FlightController fc{estimator};
  TripleBuffer<PilotCommand> commands;
  TripleBuffer<FlightTelemetry> telemetry;
  Rig() { imu.clock = &clock; }
};

TEST(FlightLoop, EachTickReadsSensesWritesAndPublishesAtTheTelemetryRate) {
  Rig r;
  ASSERT_EQ(r.fc.parameters().set("loop.telemetry_hz", 50.0f), ParamError::kOk);
  FlightLoop loop(r.imu, r.motors, r.clock, r.fc, r.commands, r.telemetry);
  int published = 0;
  FlightTelemetry t;
  for (int i = 0; i < 400; ++i) {
    loop.tick();
    r.clock.t += 2500;
    published += r.telemetry.read(t) ? 1 : 0;
  }
  EXPECT_EQ(r.imu.reads, 400);
  EXPECT_EQ(r.motors.writes, 400);
  EXPECT_EQ(published, 50);  // 400 Hz / 8
}

TEST(FlightLoop, TakesTheNewestCommandFromTheExchange) {
  Rig r;
  FlightLoop loop(r.imu, r.motors, r.clock, r.fc, r.commands, r.telemetry);
  for (int i = 0; i < 480; ++i) {  // 1.2 s: loop rate measured
    PilotCommand c;
    c.received_us = r.clock.t;
    c.sequence = static_cast<std::uint32_t>(i);
    c.arm = i > 450;
    r.commands.write(c);
    loop.tick();
    r.clock.t += 2500;
  }
  EXPECT_EQ(r.fc.state(), FlightState::kArmed);
  EXPECT_EQ(r.fc.telemetry().command_sequence, 479u);
  for (float c : r.motors.last.command) EXPECT_GT(c, 0.0f);
}

TEST(FlightLoop, FailedImuReadIsAnUnhealthySample) {
  Rig r;
  FlightLoop loop(r.imu, r.motors, r.clock, r.fc, r.commands, r.telemetry);
  r.imu.fail = true;
  loop.tick();
  EXPECT_EQ(r.fc.telemetry().imu_errors, 1u);
  EXPECT_FALSE(r.fc.telemetry().imu_healthy);
}

}  // namespace
}  // namespace swiftlet
