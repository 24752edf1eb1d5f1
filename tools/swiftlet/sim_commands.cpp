// `swiftlet sim replay` (open-loop physics replay of a motor log) and `swiftlet bench sitl`
// (real-time factor of the full stack in lockstep).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "swiftlet/sim/replay.h"
#include "swiftlet/sim/scripted_pilot.h"
#include "swiftlet/sim/simulation.h"

namespace swiftlet::cli {

namespace {

struct ReplayOptions {
  std::string vehicle = "micro_s3_cam";
  std::string motors;
  std::string out;
  float physics_hz = 1000.0f;
  float altitude = 0.0f;
};

void run_replay(const ReplayOptions& o) {
  const sim::Vehicle v = sim::load_vehicle(sim::preset_path(o.vehicle));
  const std::vector<sim::MotorSample> log = sim::load_motor_csv(o.motors);
  sim::BodyState start;
  start.position.z = -o.altitude;
  std::size_t rows = 0;
  if (o.out.empty()) {
    rows = sim::replay(v, log, o.physics_hz, start, std::cout);
  } else {
    std::ofstream file(o.out);
    if (!file) throw std::runtime_error(o.out + ": cannot write");
    rows = sim::replay(v, log, o.physics_hz, start, file);
    std::cerr << "wrote " << rows << " states to " << o.out << "\n";
  }
}

struct BenchOptions {
  std::string vehicle = "micro_s3_cam";
  double seconds = 60.0;
  int repeat = 5;
  bool json = false;
};

void run_bench(const BenchOptions& o) {
  const sim::Vehicle v = sim::load_vehicle(sim::preset_path(o.vehicle));
  std::vector<double> factors;
  int substeps = 0;
  float control_hz = 0.0f;
  for (int r = 0; r < o.repeat; ++r) {
    sim::SimConfig c;
    c.seed = static_cast<std::uint64_t>(r) + 1;
    sim::Simulation s(v, c);
    sim::ScriptedPilot pilot(s);
    pilot.arm();
    pilot.fly(2.0);  // airborne before timing
    const auto t0 = std::chrono::steady_clock::now();
    pilot.fly(o.seconds);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    factors.push_back(o.seconds / wall);
    substeps = s.substeps();
    control_hz = s.control_rate_hz();
    if (s.controller().state() != FlightState::kArmed) {
      throw std::runtime_error("the benchmark flight did not stay armed");
    }
  }
  std::vector<double> sorted = factors;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double physics_hz = static_cast<double>(control_hz) * substeps;
  if (o.json) {
    std::cout << nlohmann::json{{"vehicle", v.name},
                                {"simulated_seconds", o.seconds},
                                {"repeats", o.repeat},
                                {"realtime_factor", median},
                                {"realtime_factor_min", sorted.front()},
                                {"realtime_factor_max", sorted.back()},
                                {"control_hz", control_hz},
                                {"physics_hz", physics_hz}}
                     .dump()
              << "\n";
  } else {
    std::printf(
        "%s: %.0f s of flight (estimator, cascade, mixer, %.0f Hz physics, sensors) "
        "x%d: median %.0fx real time (min %.0f, max %.0f)\n",
        v.name.c_str(), o.seconds, physics_hz, o.repeat, median, sorted.front(), sorted.back());
  }
}

}  // namespace

void add_sim_commands(CLI::App& app) {
  CLI::App* sim = group(app, "sim", "the simulator");
  auto ro = std::make_shared<ReplayOptions>();
  auto* replay =
      sim->add_subcommand("replay", "open-loop replay of a motor-command log through the physics");
  replay->add_option("--vehicle", ro->vehicle, "vehicle file or preset name");
  replay->add_option("--motors", ro->motors, "CSV with t,m1,m2,m3,m4 (commands 0..1)")->required();
  replay->add_option("--out", ro->out, "state CSV (default: standard output)");
  replay->add_option("--physics-hz", ro->physics_hz, "physics rate")
      ->check(CLI::Range(100.0f, 100000.0f));
  replay->add_option("--altitude", ro->altitude, "start this high above the ground, m")
      ->check(CLI::Range(0.0f, 10000.0f));
  replay->callback(guarded([ro] { run_replay(*ro); }));

  CLI::App* bench = group(app, "bench", "benchmarks");
  auto bo = std::make_shared<BenchOptions>();
  auto* sitl = bench->add_subcommand("sitl", "real-time factor of the full stack in lockstep");
  sitl->add_option("--seconds", bo->seconds, "simulated seconds per run")
      ->check(CLI::Range(1.0, 3600.0));
  sitl->add_option("--repeat", bo->repeat, "runs (the median is reported)")
      ->check(CLI::Range(1, 100));
  sitl->add_option("--vehicle", bo->vehicle, "vehicle file or preset name");
  sitl->add_flag("--json", bo->json, "print one JSON object");
  sitl->callback(guarded([bo] { run_bench(*bo); }));
}

}  // namespace swiftlet::cli
