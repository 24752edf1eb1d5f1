#include "swiftlet/sim/experiments.h"

#include <cmath>

#include <gtest/gtest.h>

#include "swiftlet/params/parameters.h"

namespace swiftlet::sim {
namespace {

Vehicle micro() { return load_vehicle(preset_path("micro_s3_cam")); }

ExperimentSettings rig() {
  ExperimentSettings s;
  s.mount = Mount::kRig;
  return s;
}

TEST(Experiments, AgitationMeasuresEveryImpulse) {
  std::vector<Trace> traces;
  const auto runs = run_agitation(micro(), default_controllers()[1], 1, rig(), &traces);
  ASSERT_EQ(runs.size(), 4u);  // roll and pitch, level and holding 10 deg
  for (const AgitationRun& r : runs) {
    EXPECT_FALSE(r.crashed);
    EXPECT_GT(r.m.peak, 0.5) << r.axis << r.holding_deg;
    EXPECT_LT(r.m.peak, 30.0);
    EXPECT_GT(r.impulse_nms, 0.0);
    EXPECT_GT(r.m.settling_5pct, 0.0);
    EXPECT_LT(r.m.settling_5pct, 3.0);
  }
  ASSERT_EQ(traces.size(), 1u);
  EXPECT_GT(traces[0].t.size(), 1000u);
}

TEST(Experiments, StepsReachTheirSetPointsOnTheRig) {
  const auto runs = run_steps(micro(), default_controllers()[0], 1, rig(), nullptr);
  ASSERT_EQ(runs.size(), 8u + 16u);  // 8 steps, then 8 rapid reversals per axis
  for (const StepRun& r : runs) {
    if (r.rapid) {
      EXPECT_GT(r.m.iae, 0.0);
      continue;
    }
    EXPECT_FALSE(r.crashed);
    EXPECT_LT(r.m.steady_state_error, 1.0) << r.axis << r.amplitude_deg;
    EXPECT_LT(r.m.rise_time, 1.0);
  }
}

TEST(Experiments, TheTunerNeverReturnsSomethingWorseAndKeepsToItsBudget) {
  const TuneResult t = tune(micro(), default_controllers()[1], 8, rig());
  EXPECT_LE(t.final_cost, t.initial_cost);
  EXPECT_LE(t.evaluations, 8);
  EXPECT_EQ(t.multipliers.size(), tunable_gains(default_controllers()[1]).size());
  // Tuned gains stay inside the parameters' ranges.
  for (const auto& [name, value] : t.tuned.params) {
    if (name == "ctl.law") continue;
    const ParamDef& d = param_def(find_param(name.c_str()));
    EXPECT_GE(value, d.min) << name;
    EXPECT_LE(value, d.max) << name;
  }
}

TEST(Experiments, EveryControllerHasItsOwnTunableGains) {
  EXPECT_EQ(tunable_gains(default_controllers()[0]).size(), 5u);  // classical
  EXPECT_EQ(tunable_gains(default_controllers()[1]).size(), 6u);  // hybrid adds braking
  EXPECT_EQ(tunable_gains(default_controllers()[2]).size(), 6u);  // Betaflight-style
}

}  // namespace
}  // namespace swiftlet::sim
