// The real flight core flying the simulated micro quad, in lockstep.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "swiftlet/math/angle.h"
#include "swiftlet/math/euler.h"
#include "swiftlet/sim/scripted_pilot.h"
#include "swiftlet/sim/simulation.h"

namespace swiftlet::sim {
namespace {

Vehicle micro() { return load_vehicle(preset_path("micro_s3_cam")); }

using Pilot = ScriptedPilot;

float roll_deg(const Simulation& s) { return rad_to_deg(euler_from_quaternion(s.model().state().attitude).roll); }
float pitch_deg(const Simulation& s) { return rad_to_deg(euler_from_quaternion(s.model().state().attitude).pitch); }

TEST(ClosedLoop, HybridControllerHoldsHoverForAMinuteWithSensorNoise) {
  Simulation sim(micro(), SimConfig{});
  ASSERT_EQ(sim.controller().parameters().get_int(ParamId::kCtlLaw), 1);  // hybrid by default
  Pilot pilot(sim);
  pilot.arm();
  pilot.fly(3.0);  // take off
  ASSERT_EQ(sim.controller().state(), FlightState::kArmed);
  float worst = 0.0f;
  pilot.fly(60.0, [&] { worst = std::max({worst, std::fabs(roll_deg(sim)), std::fabs(pitch_deg(sim))}); });
  EXPECT_LT(worst, 2.0f);
  EXPECT_NEAR(sim.model().state().position.z, -1.5f, 0.3f);
  EXPECT_FALSE(sim.model().on_ground());
}

TEST(ClosedLoop, RecoversFromAnImpulseAtAnArm) {
  SimConfig c;
  // The paper's string pulled at an arm: 0.3 N down on M1 for 50 ms at t = 5 s.
  c.impulses.push_back({5.0, 0.05, {0.0f, 0.0f, 0.3f}, {0.0424f, 0.0424f, 0.0f}});
  Simulation sim(micro(), c);
  Pilot pilot(sim);
  pilot.arm();
  pilot.fly(5.0 - sim.time());
  float peak = 0.0f;
  pilot.fly(1.0, [&] { peak = std::max(peak, std::fabs(roll_deg(sim))); });
  EXPECT_GT(peak, 3.0f);  // the impulse knocked it over a bit
  pilot.fly(2.0);
  EXPECT_LT(std::fabs(roll_deg(sim)), 1.5f);
  EXPECT_LT(std::fabs(pitch_deg(sim)), 1.5f);
}

TEST(ClosedLoop, LinkLossFailsafeBringsAHoveringVehicleDownAndDisarms) {
  Simulation sim(micro(), SimConfig{});
  Pilot pilot(sim);
  pilot.arm();
  pilot.cmd.yaw = 0.3f;  // turning on the spot when the link drops
  pilot.fly(4.0);
  sim.set_link(false);
  sim.run(0.6);  // past the 0.5 s timeout
  EXPECT_EQ(sim.controller().state(), FlightState::kFailsafe);
  float worst_tilt = 0.0f;
  bool landed = false;
  sim.run(25.0, [&](const Simulation& s) {
    landed = landed || s.model().on_ground();
    if (!s.model().on_ground()) {
      worst_tilt = std::max(worst_tilt, rad_to_deg(tilt_angle(s.model().state().attitude)));
    }
  });
  EXPECT_LT(worst_tilt, 3.0f);  // held level all the way down
  EXPECT_TRUE(landed);
  EXPECT_EQ(sim.controller().state(), FlightState::kDisarmed);
  EXPECT_EQ(sim.controller().state_machine().last_disarm(), DisarmReason::kLanded);
  EXPECT_LT(rad_to_deg(tilt_angle(sim.model().state().attitude)), 1.0f);  // upright
}

TEST(ClosedLoop, OnTheRigTheControllerHoldsLevelAgainstAnImpulse) {
  SimConfig c;
  c.mount = Mount::kRig;
  c.impulses.push_back({3.0, 0.05, {0.0f, 0.0f, 0.5f}, {-0.0424f, 0.0424f, 0.0f}});
  Simulation sim(micro(), c);
  PilotCommand cmd;
  sim.set_pilot(cmd);
  sim.run(1.2);
  cmd.arm = true;
  cmd.throttle = 0.5f;
  sim.set_pilot(cmd);
  float peak = 0.0f;
  sim.run(3.0, [&](const Simulation& s) { if (s.time() > 3.0) peak = std::max(peak, std::fabs(pitch_deg(s))); });
  EXPECT_GT(peak, 1.0f);
  EXPECT_LT(std::fabs(pitch_deg(sim)), 1.0f);
  EXPECT_EQ(sim.model().state().position, (Vec3{0.0f, 0.0f, -1.0f}));
}

TEST(ClosedLoop, WindBlowsALevelHoverDownwindWithGusts) {
  SimConfig c;
  c.wind.mean = {3.0f, 0.0f, 0.0f};  // 3 m/s toward north
  c.wind.gust_sigma = 1.0f;
  Simulation sim(micro(), c);
  Pilot pilot(sim);
  pilot.arm();
  pilot.fly(8.0);  // sticks centred: the vehicle holds level and drifts with the air
  EXPECT_GT(sim.model().state().velocity.x, 1.0f);
  EXPECT_GT(sim.model().state().position.x, 2.0f);
  EXPECT_NE(sim.model().wind(), c.wind.mean);  // gusts on top of the mean
}

std::vector<BodyState> trajectory(std::uint64_t seed) {
  SimConfig c;
  c.seed = seed;
  c.impulses.push_back({2.0, 0.05, {0.1f, 0.0f, 0.2f}, {0.0424f, -0.0424f, 0.0f}});
  c.wind.gust_sigma = 0.5f;  // seeded gusts are part of the determinism promise
  Simulation sim(micro(), c);
  Pilot pilot(sim);
  pilot.arm();
  std::vector<BodyState> out;
  pilot.fly(3.0, [&] { out.push_back(sim.model().state()); });
  return out;
}

bool bitwise_equal(const std::vector<BodyState>& a, const std::vector<BodyState>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(BodyState)) == 0;
}

TEST(ClosedLoop, SameSeedSameTrajectoryBitForBit) {
  const auto a = trajectory(42), b = trajectory(42), c = trajectory(43);
  EXPECT_TRUE(bitwise_equal(a, b));
  EXPECT_FALSE(bitwise_equal(a, c));  // the seed does drive the sensor noise
}

}  // namespace
}  // namespace swiftlet::sim
