#include "swiftlet/control/attitude_controller.h"

#include <cmath>

#include <gtest/gtest.h>

#include "swiftlet/flight/controller_settings.h"

namespace swiftlet {
namespace {

AttitudeControllerSettings from_params(void (*edit)(ParameterTable&) = nullptr) {
  ParameterTable p;
  if (edit != nullptr) edit(p);
  return attitude_settings(p);
}

AttitudeMeasurement level() { return {}; }

TEST(AttitudeController, CascadeTurnsAngleErrorIntoRateSetpointThenTorque) {
  AttitudeController c;
  c.configure(from_params());
  const TorqueCommand t = c.update({true, 10.0f, -5.0f, 0.0f}, level(), {});
  // Angle loop: rate set-point = kp * error (+ I, D terms small on the first tick).
  EXPECT_NEAR(c.terms(kRoll).rate_setpoint, 6.0f * 10.0f, 1.0f);
  EXPECT_NEAR(c.terms(kPitch).rate_setpoint, 6.0f * -5.0f, 1.0f);
  EXPECT_GT(t.roll, 0.0f);  // roll right wanted: positive roll torque
  EXPECT_LT(t.pitch, 0.0f);
  EXPECT_FLOAT_EQ(t.yaw, 0.0f);
}

TEST(AttitudeController, AngleLoopRateSetpointIsLimited) {
  AttitudeController c;
  c.configure(from_params());
  c.update({true, 90.0f, 0.0f, 0.0f}, level(), {});
  EXPECT_FLOAT_EQ(c.terms(kRoll).rate_setpoint, 300.0f);  // ctl.angle_rate_limit
}

TEST(AttitudeController, RateModeSkipsTheAngleLoop) {
  AttitudeController c;
  c.configure(from_params());
  c.update({false, 120.0f, 0.0f, 30.0f}, level(), {});
  EXPECT_FLOAT_EQ(c.terms(kRoll).rate_setpoint, 120.0f);
  EXPECT_FLOAT_EQ(c.terms(kYaw).rate_setpoint, 30.0f);
  EXPECT_FLOAT_EQ(c.terms(kRoll).angle_p, 0.0f);
}

TEST(AttitudeController, SingleLoopDrivesTorqueFromAngleError) {
  AttitudeController c;
  c.configure(from_params([](ParameterTable& p) { p.set(ParamId::kCtlStructure, 1.0f); }));
  AttitudeMeasurement m;
  m.roll_deg = 2.0f;
  const TorqueCommand t = c.update({true, 10.0f, 0.0f, 0.0f}, m, {});
  // single.roll.kp 0.012 torque/deg * 8 deg (+ I on the first tick).
  EXPECT_NEAR(t.roll, 0.012f * 8.0f, 1e-3f);
  EXPECT_FLOAT_EQ(c.terms(kRoll).rate_setpoint, 0.0f);  // no rate loop on roll
}

TEST(AttitudeController, HybridLawScalesAngleLoopDerivative) {
  AttitudeController hybrid, classical;
  hybrid.configure(from_params());
  classical.configure(from_params([](ParameterTable& p) { p.set(ParamId::kCtlLaw, 0.0f); }));
  AttitudeMeasurement m;
  m.rate_dps[kRoll] = 50.0f;
  // Roll error 25 deg: S_roll(25) = 50 / (22*28*0.2 + 1) = 0.4024.
  hybrid.update({true, 25.0f, 0.0f, 0.0f}, m, {});
  classical.update({true, 25.0f, 0.0f, 0.0f}, m, {});
  EXPECT_NEAR(hybrid.terms(kRoll).selective_factor, 50.0f / (22.0f * 28.0f * 0.2f + 1.0f), 1e-5f);
  EXPECT_FLOAT_EQ(classical.terms(kRoll).selective_factor, 1.0f);
  EXPECT_NEAR(hybrid.terms(kRoll).angle_d,
              hybrid.terms(kRoll).selective_factor * classical.terms(kRoll).angle_d, 1e-4f);
}

TEST(AttitudeController, FixedPointBankTracksFloatBank) {
  AttitudeController f, q;
  f.configure(from_params());
  q.configure(from_params([](ParameterTable& p) { p.set(ParamId::kCtlFixedPoint, 1.0f); }));
  float worst = 0.0f;
  for (int i = 0; i < 2000; ++i) {
    const float t = static_cast<float>(i) / 400.0f;
    AttitudeMeasurement m;
    m.roll_deg = 8.0f * std::sin(3.0f * t);
    m.pitch_deg = -4.0f * std::sin(5.0f * t);
    m.rate_dps[kRoll] = 24.0f * std::cos(3.0f * t);
    m.rate_dps[kPitch] = -20.0f * std::cos(5.0f * t);
    m.rate_dps[kYaw] = 10.0f * std::sin(t);
    m.throttle = 0.5f;
    const AttitudeTarget target{true, 5.0f, 0.0f, 20.0f};
    const TorqueCommand a = f.update(target, m, {true, false});
    const TorqueCommand b = q.update(target, m, {true, false});
    worst = std::max({worst, std::fabs(a.roll - b.roll), std::fabs(a.pitch - b.pitch),
                      std::fabs(a.yaw - b.yaw)});
  }
  EXPECT_LT(worst, 2e-3f);  // torque range +-1
}

TEST(AttitudeController, BetaflightLawUsesItsRateController) {
  AttitudeController c;
  c.configure(from_params([](ParameterTable& p) { p.set(ParamId::kCtlLaw, 2.0f); }));
  EXPECT_EQ(c.settings().law, ControlLaw::kBetaflightStyle);
  EXPECT_EQ(c.settings().structure, ControlStructure::kCascade);
  const TorqueCommand t = c.update({false, 100.0f, 0.0f, 0.0f}, level(), {});
  EXPECT_NEAR(t.roll, 0.0025f * 100.0f + 0.02f * 100.0f / 400.0f, 0.02f);
}

TEST(AttitudeController, ResetClearsIntegrators) {
  AttitudeController c;
  c.configure(from_params());
  for (int i = 0; i < 400; ++i) c.update({true, 5.0f, 0.0f, 0.0f}, level(), {true, false});
  EXPECT_NE(c.terms(kRoll).angle_i, 0.0f);
  c.reset();
  c.update({true, 0.0f, 0.0f, 0.0f}, level(), {false, false});
  EXPECT_FLOAT_EQ(c.terms(kRoll).angle_i, 0.0f);
}

}  // namespace
}  // namespace swiftlet
