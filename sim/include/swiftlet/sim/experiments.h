// The seed paper's control experiments, reproducible: impulse "agitation" and set-point steps,
// flown by the real flight core in the simulator, for the classical PID, the paper's hybrid
// PID and the Betaflight-style baseline, at the default ("paper-style") gains and after tuning
// each with the same optimiser, budget and cost. docs/experiments.md explains setup and metrics.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "swiftlet/sim/quad_model.h"
#include "swiftlet/sim/response_metrics.h"
#include "swiftlet/sim/vehicle.h"

namespace swiftlet::sim {

struct Controller {
  std::string name;                      // classical, hybrid, betaflight
  std::map<std::string, double> params;  // parameter overrides on top of the vehicle's
};

// The three laws at their default gains (ctl.law 0, 1, 2).
std::vector<Controller> default_controllers();

struct Trace {  // one run, for CSV and plots
  std::string label;
  std::vector<double> t, roll, pitch, roll_sp, pitch_sp, effort;
};

struct AgitationRun {
  std::string controller;
  std::uint64_t seed = 0;
  char axis = 'r';           // 'r' roll, 'p' pitch
  double holding_deg = 0.0;  // attitude commanded while the impulse hits
  double impulse_nms = 0.0;  // angular impulse delivered, N m s
  DisturbanceMetrics m;
  double peak_per_impulse = 0.0;  // deg per mN m s
  double effort = 0.0;            // integral of squared motor differential, s
  bool crashed = false;
};

struct StepRun {
  std::string controller;
  std::uint64_t seed = 0;
  char axis = 'r';
  double amplitude_deg = 0.0;
  bool rapid = false;  // part of a rapid series (+-A every 0.25 s): only IAE is meaningful
  StepMetrics m;
  bool crashed = false;
};

struct ExperimentSettings {
  Mount mount = Mount::kFree;
  double impulse_force = 0.3;      // N at an arm, for impulse_duration
  double impulse_duration = 0.05;  // s
  std::vector<double> step_amplitudes{10.0, -10.0, 20.0, -20.0};  // deg
  std::vector<double> holding_angles{0.0, 10.0};                  // deg held while the impulse hits
  bool rapid_changes = true;  // steps: also a rapid series of +-10 deg set-point reversals
  bool keep_traces = false;
};

std::vector<AgitationRun> run_agitation(const Vehicle& v, const Controller& c, std::uint64_t seed,
                                        const ExperimentSettings& s, std::vector<Trace>* traces);
std::vector<StepRun> run_steps(const Vehicle& v, const Controller& c, std::uint64_t seed,
                               const ExperimentSettings& s, std::vector<Trace>* traces);

// The tuning cost: mean step IAE / |A| over roll and pitch +-10 deg steps plus mean agitation
// IAE / 5 deg over neutral roll and pitch impulses (both in seconds), 100 per crashed run.
double tuning_cost(const Vehicle& v, const Controller& c, std::uint64_t seed,
                   const ExperimentSettings& s);

// The gains the tuner may scale for a controller (roll and pitch tied), as parameter names.
std::vector<std::vector<std::string>> tunable_gains(const Controller& c);

struct TuneResult {
  Controller tuned;
  double initial_cost = 0.0, final_cost = 0.0;
  int evaluations = 0;
  std::map<std::string, double> multipliers;  // first parameter name of each group -> scale
};

// Compass (pattern) search in log2 of one multiplier per gain group: from x1, try x2^(+-step) on
// each coordinate in turn, keep any improvement, halve the step when a full sweep finds none;
// stops after `budget` cost evaluations or at step < 1/16. Deterministic (fixed seed).
TuneResult tune(const Vehicle& v, const Controller& start, int budget, const ExperimentSettings& s,
                const std::function<void(int, double)>& progress = {});

}  // namespace swiftlet::sim
