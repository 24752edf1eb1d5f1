// Scores on the real BROAD recordings in ../shared/data/broad (skipped when absent).
#include <filesystem>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "broad_trial.h"
#include "orientation_error.h"
#include "swiftlet/estimation/inertial_lowpass_ahrs.h"
#include "swiftlet/estimation/madgwick.h"

#ifndef SWIFTLET_BROAD_DIR
#define SWIFTLET_BROAD_DIR "../shared/data/broad"
#endif

namespace swiftlet::ahrs {
namespace {

struct Published {  // BROAD example code, Madgwick C code, beta = 0.12 (README of the data)
  const char* trial;
  double total, heading, inclination;
};
constexpr Published kPublished[] = {
    {"02_undisturbed_slow_rotation_B", 1.50, 1.26, 0.80},
    {"07_undisturbed_fast_rotation_B", 5.00, 4.33, 2.50},
    {"15_undisturbed_fast_translation_A", 12.30, 11.41, 4.62},
    {"24_disturbed_tapping_A", 1.77, 1.24, 1.26},
};

const BroadTrial* trial(const std::string& name) {
  static std::map<std::string, LoadResult> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    const std::string path = std::string(SWIFTLET_BROAD_DIR) + "/" + name + ".csv";
    it = cache.emplace(name, load_broad_csv(path)).first;
  }
  return it->second.ok ? &it->second.trial : nullptr;
}

#define REQUIRE_BROAD()                                                                     \
  if (!std::filesystem::is_directory(SWIFTLET_BROAD_DIR)) {                                 \
    GTEST_SKIP() << "BROAD data not found at " SWIFTLET_BROAD_DIR " (../shared is absent)"; \
  }

OrientationErrors madgwick_012(const BroadTrial& t) {
  MadgwickSettings s;
  s.beta = 0.12f;
  s.use_magnetometer = true;
  Madgwick m(s);
  return evaluate(t, m, true);
}

OrientationErrors inertial(const BroadTrial& t, bool mag) {
  InertialLowPassSettings s;  // the defaults: one parameter set for every trial
  s.sample_rate_hz = static_cast<float>(t.sample_rate_hz);
  s.use_magnetometer = mag;
  InertialLowPassAhrs f(s);
  return evaluate(t, f, mag);
}

// Fidelity: the report's equations at beta = 0.12 land near the published inclination RMSE.
// Measured deviation: +0.09, +0.155, +0.11, +0.003 deg (trials 02, 07, 15, 24); total RMSE
// does not reproduce (see docs/ahrs.md), so it is reported, not asserted.
TEST(BroadScore, MadgwickReproducesPublishedInclination) {
  REQUIRE_BROAD();
  for (const Published& p : kPublished) {
    const BroadTrial* t = trial(p.trial);
    ASSERT_NE(t, nullptr) << p.trial;
    const OrientationErrors e = madgwick_012(*t);
    EXPECT_NEAR(e.inclination_rmse_deg, p.inclination, 0.2) << p.trial;
    EXPECT_GT(e.samples_scored, 20000u) << p.trial;
    RecordProperty(std::string(p.trial) + "_total", std::to_string(e.total_rmse_deg));
  }
}

// The improved estimator, one parameter set, against Madgwick beta = 0.12 run here and against
// the published figures: at least 20 % lower inclination RMSE on average.
TEST(BroadScore, InertialFilterBeatsMadgwickInclinationByTwentyPercent) {
  REQUIRE_BROAD();
  double ours = 0.0, madgwick = 0.0, published = 0.0;
  for (const Published& p : kPublished) {
    const BroadTrial* t = trial(p.trial);
    ASSERT_NE(t, nullptr) << p.trial;
    const OrientationErrors e = inertial(*t, true);
    ours += e.inclination_rmse_deg / 4;
    madgwick += madgwick_012(*t).inclination_rmse_deg / 4;
    published += p.inclination / 4;
    EXPECT_LT(e.inclination_rmse_deg, p.inclination) << p.trial;  // better on every trial
  }
  EXPECT_LE(ours, 0.8 * madgwick);
  EXPECT_LE(ours, 0.8 * published);
}

TEST(BroadScore, SixAxisInclinationMatchesNineAxis) {
  // The magnetometer only turns heading in the inertial filter: inclination must not depend on it.
  REQUIRE_BROAD();
  const BroadTrial* t = trial(kPublished[1].trial);
  ASSERT_NE(t, nullptr);
  EXPECT_NEAR(inertial(*t, false).inclination_rmse_deg, inertial(*t, true).inclination_rmse_deg,
              0.05);
}

}  // namespace
}  // namespace swiftlet::ahrs
