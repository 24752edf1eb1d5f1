// `swiftlet ahrs-eval FILE.csv`: runs an attitude estimator over a BROAD trial and prints the
// total, heading and inclination RMSE as BROAD computes them.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "broad_trial.h"
#include "commands.h"
#include "orientation_error.h"
#include "swiftlet/estimation/inertial_lowpass_ahrs.h"
#include "swiftlet/estimation/madgwick.h"

namespace swiftlet::cli {

namespace {
struct Options {
  std::string file;
  std::string filter = "inertial";
  float tau_acc = 3.0f;
  float bias_gain = -1.0f;  // < 0: the estimator's default
  double beta = 0.12;       // double so the JSON echoes what was typed
  bool mag = true;
  bool no_mag = false;
  std::string mag_reference = "published";
  bool json = false;
};

int run(const Options& o) {
  const ahrs::LoadResult loaded = ahrs::load_broad_csv(o.file);
  if (!loaded.ok) {
    std::cerr << "error: " << loaded.error << "\n";
    return 1;
  }
  const bool use_mag = !o.no_mag;
  MadgwickSettings ms;
  ms.beta = static_cast<float>(o.beta);
  ms.use_magnetometer = use_mag;
  ms.mag_reference = o.mag_reference == "original-code" ? MadgwickMagReference::kOriginalCode
                                                        : MadgwickMagReference::kAsPublished;
  Madgwick madgwick(ms);
  InertialLowPassSettings is;
  is.sample_rate_hz = static_cast<float>(loaded.trial.sample_rate_hz);
  is.use_magnetometer = use_mag;
  is.tau_acc = o.tau_acc;
  if (o.bias_gain >= 0.0f) is.bias_motion_gain = o.bias_gain;
  InertialLowPassAhrs inertial(is);
  AttitudeEstimator& estimator =
      o.filter == "madgwick" ? static_cast<AttitudeEstimator&>(madgwick) : inertial;
  const ahrs::OrientationErrors e = ahrs::evaluate(loaded.trial, estimator, use_mag);
  if (o.json) {
    nlohmann::json j = {{"file", o.file},
                        {"filter", o.filter},
                        {"mag", use_mag},
                        {"total_rmse_deg", e.total_rmse_deg},
                        {"heading_rmse_deg", e.heading_rmse_deg},
                        {"inclination_rmse_deg", e.inclination_rmse_deg},
                        {"samples_scored", e.samples_scored},
                        {"invalid_imu_rows", loaded.trial.invalid_imu_rows}};
    if (o.filter == "madgwick") {
      j["beta"] = o.beta;
      j["mag_reference"] = o.mag_reference;
    } else {
      j["tau_acc"] = o.tau_acc;
    }
    std::cout << j.dump() << "\n";
  } else {
    std::printf("%s  %s%s  total %.3f deg  heading %.3f deg  inclination %.3f deg  (%zu samples)\n",
                loaded.trial.name.c_str(), o.filter.c_str(), use_mag ? " 9-axis" : " 6-axis",
                e.total_rmse_deg, e.heading_rmse_deg, e.inclination_rmse_deg, e.samples_scored);
  }
  return 0;
}
}  // namespace

void add_ahrs_eval_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("ahrs-eval", "score an attitude estimator on a BROAD trial (CSV)");
  cmd->add_option("file", o->file, "BROAD trial CSV (../shared/data/broad/*.csv)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--filter", o->filter,
                  "estimator: madgwick (2010 report) or inertial (VQF-style, the default)")
      ->check(CLI::IsMember({"madgwick", "inertial"}));
  cmd->add_option("--tau-acc", o->tau_acc, "inertial: accelerometer low-pass time constant, s")
      ->check(CLI::Range(0.05f, 100.0f));
  cmd->add_option("--bias-gain", o->bias_gain, "inertial: in-motion gyro-bias gain, 1/s")
      ->check(CLI::Range(0.0f, 10.0f));
  cmd->add_option("--beta", o->beta, "Madgwick gain beta, rad/s")->check(CLI::Range(0.0, 10.0));
  cmd->add_flag("--mag", o->mag, "use the magnetometer (9-axis, default)");
  cmd->add_flag("--no-mag", o->no_mag, "ignore the magnetometer (6-axis)");
  cmd->add_option("--mag-reference", o->mag_reference,
                  "Madgwick magnetic reference: published (report) or original-code (b/2)")
      ->check(CLI::IsMember({"published", "original-code"}));
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o] {
    const int rc = run(*o);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace swiftlet::cli
