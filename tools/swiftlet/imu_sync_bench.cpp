// `swiftlet bench imu-sync`: how old the IMU sample is when the control step uses it, with the
// loop woken by a timer (the IMU's clock beating against it) and by the IMU's data-ready, in the
// same command: lockstep (exact, the simulated clocks only) and real time (the host's wake-up
// latency on top, as on a loaded S3). Figures are whole-run nearest-rank percentiles, plus the
// flight core's own loop statistics (LoopStats, one-second windows) from the last window.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "commands.h"
#include "swiftlet/math/angle.h"
#include "swiftlet/math/euler.h"
#include "swiftlet/sim/jitter_histogram.h"
#include "swiftlet/sim/realtime_drone.h"
#include "swiftlet/sim/scripted_pilot.h"
#include "swiftlet/sim/simulation.h"

namespace swiftlet::cli {

namespace {

struct Options {
  double seconds = 5.0;
  std::string vehicle = "micro_s3_cam";
  double drift_ppm = 2000.0;
  bool skip_realtime = false;
  bool json = false;
};

struct Row {
  std::string clock, mode;
  std::uint32_t age_p50_us = 0, age_p99_us = 0, age_max_us = 0;
  std::uint32_t loop_age_p50_us = 0, loop_age_p99_us = 0;  // the flight core's LoopStats
  std::uint32_t jitter_p99_us = 0;
  double rate_hz = 0.0;
  double hover_rms_deg = -1.0;  // lockstep: roll/pitch RMS in a noisy hover (< 0: not flown)
};

sim::SimConfig config_for(sim::ImuTiming timing, const Options& o) {
  sim::SimConfig c;
  c.imu_clock.timing = timing;
  c.imu_clock.drift_ppm = o.drift_ppm;
  return c;
}

// Lockstep: takes off and hovers with sensor noise for the run (the sample's content is taken at
// its instant here, so the age reaches the control loop); the truth's roll/pitch RMS is kept.
Row lockstep(const sim::Vehicle& v, sim::ImuTiming timing, const Options& o) {
  sim::Simulation s(v, config_for(timing, o));
  sim::ScriptedPilot pilot(s);
  pilot.arm();
  pilot.fly(3.0);
  sim::JitterHistogram age;
  double sum_sq = 0.0;
  long n = 0;
  pilot.fly(o.seconds, [&] {
    age.add(s.last_sample_age_us());
    const EulerZyx e = euler_from_quaternion(s.model().state().attitude);
    sum_sq += static_cast<double>(e.roll * e.roll + e.pitch * e.pitch);
    ++n;
  });
  const LoopTiming& loop = s.controller().telemetry().loop;
  Row r{"lockstep",         sim::to_string(timing), age.percentile(0.5),    age.percentile(0.99),
        age.max(),          loop.sample_age_p50_us, loop.sample_age_p99_us, loop.jitter_p99_us,
        s.control_rate_hz()};
  r.hover_rms_deg = n > 0 ? static_cast<double>(rad_to_deg(
                                static_cast<float>(std::sqrt(sum_sq / static_cast<double>(n)))))
                          : -1.0;
  return r;
}

Row realtime(const sim::Vehicle& v, sim::ImuTiming timing, const Options& o,
             const std::string& key_path) {
  sim::RealtimeOptions r;
  r.bind = {0x7f000001, static_cast<std::uint16_t>(20000 + getpid() % 10000)};
  r.duration_s = o.seconds;
  r.key_path = key_path;
  r.sim = config_for(timing, o);
  r.log = [](hal::LogLevel, const char*) {
  };  // the drone's log lines are not the benchmark's output
  LoopTiming loop;
  r.observe = [&](const sim::Simulation& s) { loop = s.controller().telemetry().loop; };
  std::atomic<bool> stop{false};
  const sim::RealtimeSummary s = sim::run_realtime(v, r, stop);
  if (!s.error.empty()) fail_with(s.error);
  return {"real time",
          sim::to_string(timing),
          s.sample_age_p50_us,
          s.sample_age_p99_us,
          0,
          loop.sample_age_p50_us,
          loop.sample_age_p99_us,
          s.jitter_p99_us,
          s.achieved_rate_hz};
}

void run(const Options& o) {
  const sim::Vehicle v = sim::load_vehicle(sim::preset_path(o.vehicle));
  std::vector<Row> rows;
  for (sim::ImuTiming t : {sim::ImuTiming::kTimer, sim::ImuTiming::kDataReady})
    rows.push_back(lockstep(v, t, o));
  if (!o.skip_realtime) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("swiftlet-imu-sync-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    for (sim::ImuTiming t : {sim::ImuTiming::kTimer, sim::ImuTiming::kDataReady}) {
      rows.push_back(realtime(v, t, o, (dir / "key").string()));
    }
    std::filesystem::remove_all(dir);
  }
  if (o.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const Row& r : rows) {
      j.push_back({{"clock", r.clock},
                   {"wake", r.mode},
                   {"sample_age_p50_us", r.age_p50_us},
                   {"sample_age_p99_us", r.age_p99_us},
                   {"loop_stats_age_p50_us", r.loop_age_p50_us},
                   {"loop_stats_age_p99_us", r.loop_age_p99_us},
                   {"jitter_p99_us", r.jitter_p99_us},
                   {"rate_hz", r.rate_hz},
                   {"hover_attitude_rms_deg",
                    r.hover_rms_deg >= 0.0 ? nlohmann::json(r.hover_rms_deg) : nlohmann::json()}});
    }
    std::cout
        << nlohmann::json{{"seconds", o.seconds}, {"drift_ppm", o.drift_ppm}, {"runs", j}}.dump()
        << "\n";
    return;
  }
  std::printf(
      "IMU sample age at the control step, %.0f s per run, IMU clock %+.0f ppm against the "
      "timer\n\n",
      o.seconds, o.drift_ppm);
  std::printf(
      "| clock | woken by | age p50 us | age p99 us | LoopStats p50/p99 us | jitter p99 us | rate "
      "Hz | hover roll/pitch RMS |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    char rms[32] = "-";
    if (r.hover_rms_deg >= 0.0) std::snprintf(rms, sizeof rms, "%.3f deg", r.hover_rms_deg);
    std::printf("| %s | %s | %u | %u | %u / %u | %u | %.1f | %s |\n", r.clock.c_str(),
                r.mode.c_str(), r.age_p50_us, r.age_p99_us, r.loop_age_p50_us, r.loop_age_p99_us,
                r.jitter_p99_us, r.rate_hz, rms);
  }
}

}  // namespace

void add_imu_sync_bench_command(CLI::App& app) {
  CLI::App* bench = group(app, "bench", "benchmarks");
  auto o = std::make_shared<Options>();
  auto* cmd = bench->add_subcommand(
      "imu-sync", "IMU sample age at the control step: timer vs data-ready wake-up");
  cmd->add_option("--seconds", o->seconds, "seconds per run")->check(CLI::Range(1.0, 600.0));
  cmd->add_option("--vehicle", o->vehicle, "vehicle file or preset name");
  cmd->add_option("--drift-ppm", o->drift_ppm, "the IMU clock against the timer")
      ->check(CLI::Range(-20000.0, 20000.0));
  cmd->add_flag("--skip-realtime", o->skip_realtime, "lockstep only");
  cmd->add_flag("--json", o->json, "print the runs as JSON");
  cmd->callback(guarded([o] { run(*o); }));
}

}  // namespace swiftlet::cli
