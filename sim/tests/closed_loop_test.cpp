// The real flight core flying the simulated micro quad, in lockstep.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "swiftlet/math/angle.h"
#include "swiftlet/math/euler.h"
#include "swiftlet/sim/random.h"
#include "swiftlet/sim/scripted_pilot.h"
#include "swiftlet/sim/simulation.h"

namespace swiftlet::sim {
namespace {

Vehicle micro() { return load_vehicle(preset_path("micro_s3_cam")); }

using Pilot = ScriptedPilot;

float roll_deg(const Simulation& s) {
  return rad_to_deg(euler_from_quaternion(s.model().state().attitude).roll);
}
float pitch_deg(const Simulation& s) {
  return rad_to_deg(euler_from_quaternion(s.model().state().attitude).pitch);
}

TEST(ClosedLoop, HybridControllerHoldsHoverForAMinuteWithSensorNoise) {
  Simulation sim(micro(), SimConfig{});
  ASSERT_EQ(sim.controller().parameters().get_int(ParamId::kCtlLaw), 1);  // hybrid by default
  Pilot pilot(sim);
  pilot.arm();
  pilot.fly(3.0);  // take off
  ASSERT_EQ(sim.controller().state(), FlightState::kArmed);
  float worst = 0.0f;
  pilot.fly(60.0, [&] {
    worst = std::max({worst, std::fabs(roll_deg(sim)), std::fabs(pitch_deg(sim))});
  });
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

// Link loss at a random moment of a hover with small stick movements, over many seeds: every run
// levels within 0.5 s of entering failsafe, descends, lands, and disarms upright.
TEST(ClosedLoop, LinkLossAtARandomMomentAlwaysEndsLandedAndUpright) {
  float worst_tilt = 0.0f;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SimConfig c;
    c.seed = seed;
    c.wind.gust_sigma = 0.3f;
    Simulation sim(micro(), c);
    Pilot pilot(sim);
    pilot.arm();
    Random rng(seed, 99);
    const double cut = 3.0 + 3.0 * static_cast<double>(rng.uniform());
    pilot.fly(cut, [&] {  // gentle +-3 deg stick movements while hovering
      pilot.cmd.roll = 0.1f * std::sin(static_cast<float>(sim.time()) * 2.0f);
      pilot.cmd.pitch = 0.1f * std::cos(static_cast<float>(sim.time()) * 1.3f);
    });
    const double cut_at = sim.time();
    sim.set_link(false);
    double failsafe_at = -1.0;
    float tilt_after_half_second = 0.0f;
    bool landed = false;
    sim.run(30.0, [&](const Simulation& s) {
      if (failsafe_at < 0 && s.controller().state() == FlightState::kFailsafe)
        failsafe_at = s.time();
      if (failsafe_at > 0 && s.time() > failsafe_at + 0.5 && !s.model().on_ground()) {
        tilt_after_half_second =
            std::max(tilt_after_half_second, rad_to_deg(tilt_angle(s.model().state().attitude)));
      }
      landed = landed || s.model().on_ground();
    });
    EXPECT_GT(failsafe_at, cut_at + 0.49) << "seed " << seed;  // fs.timeout 0.5 s
    EXPECT_LT(failsafe_at, cut_at + 0.51) << "seed " << seed;
    // "Level": within 3 deg (the estimate's residual after the stick movements, in gusts).
    EXPECT_LT(tilt_after_half_second, 3.0f) << "seed " << seed;
    worst_tilt = std::max(worst_tilt, tilt_after_half_second);
    EXPECT_TRUE(landed) << "seed " << seed;
    EXPECT_EQ(sim.controller().state(), FlightState::kDisarmed) << "seed " << seed;
    EXPECT_EQ(sim.controller().state_machine().last_disarm(), DisarmReason::kLanded)
        << "seed " << seed;
    EXPECT_LT(rad_to_deg(tilt_angle(sim.model().state().attitude)), 1.0f) << "seed " << seed;
  }
  RecordProperty("worst_tilt_after_0_5s_deg", std::to_string(worst_tilt));
  std::printf("worst tilt 0.5 s into failsafe over 20 seeds: %.2f deg\n",
              static_cast<double>(worst_tilt));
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
  sim.run(3.0, [&](const Simulation& s) {
    if (s.time() > 3.0) peak = std::max(peak, std::fabs(pitch_deg(s)));
  });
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
