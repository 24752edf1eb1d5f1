// `swiftlet sim` (the simulated drone on the network, the drone's own task bodies in real
// time), `swiftlet sim replay` (open-loop physics replay of a motor log) and `swiftlet bench
// sitl` (real-time factor of the full stack in lockstep).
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
#include "swiftlet/sim/realtime_drone.h"
#include "swiftlet/sim/replay.h"
#include "swiftlet/sim/scripted_pilot.h"
#include "swiftlet/sim/simulation.h"
#include "udp_socket.h"

namespace swiftlet::cli {

namespace {

// --- swiftlet sim: the simulated drone on the network
// ------------------------------------------------------------------------

struct SimOptions {
  std::string address = "127.0.0.1:14650";
  std::string ground;
  std::string vehicle = "micro_s3_cam";
  std::string threads = "dual";
  std::string key;
  std::string mount = "hover";
  float telemetry_hz = 50.0f;
  double duration = 0.0;
  double load = 0.0;
  std::uint64_t seed = 1;
  float rate_hz = 0.0f;  // 0: the vehicle's ctl.rate_hz (400 by default)
  bool json = false;
  bool camera = true;
  std::string video_to;
  int video_quality = 50;
  int video_parity = 0;
  float video_fps = 25.0f;
  std::string imu_timing = "timer";
  double imu_drift_ppm = 2000.0;
  double data_ready_lost = -1.0;
};

sim::ImuTiming imu_timing_from(const std::string& name) {
  if (name == "at-tick") return sim::ImuTiming::kAtTick;
  if (name == "data-ready") return sim::ImuTiming::kDataReady;
  return sim::ImuTiming::kTimer;
}

void run_sim(const SimOptions& o) {
  sim::RealtimeOptions r;
  if (!ports::parse_endpoint(o.address, 14650, r.bind))
    fail_with("bad --address '" + o.address + "'");
  if (!o.ground.empty() && !ports::parse_endpoint(o.ground, 14650, r.ground))
    fail_with("bad --ground '" + o.ground + "'");
  r.dual_threads = o.threads == "dual";
  r.telemetry_hz = o.telemetry_hz;
  r.duration_s = o.duration;
  r.key_path = o.key;
  r.sim.seed = o.seed;
  r.sim.mount = o.mount == "rig" ? sim::Mount::kRig : sim::Mount::kFree;
  r.sim.imu_clock.timing = imu_timing_from(o.imu_timing);
  r.sim.imu_clock.drift_ppm = o.imu_drift_ppm;
  r.sim.imu_clock.data_ready_lost_s = o.data_ready_lost;
  r.comms_load_bytes_per_s = o.load;
  r.camera = o.camera;
  r.camera_settings.quality = o.video_quality;
  r.camera_settings.fps = o.video_fps;
  r.chunker.parity_chunks = static_cast<std::uint8_t>(o.video_parity);
  if (!o.video_to.empty() &&
      !ports::parse_endpoint(o.video_to, video::kDefaultVideoPort, r.video_to)) {
    fail_with("bad --video-to '" + o.video_to + "'");
  }
  sim::Vehicle v = sim::load_vehicle(sim::preset_path(o.vehicle));
  if (o.rate_hz > 0.0f) v.parameters["ctl.rate_hz"] = o.rate_hz;
  stop_on_signals();
  std::cerr << "swiftlet sim: " << v.name << " listening on " << ports::to_string(r.bind) << " ("
            << o.threads << " thread" << (r.dual_threads ? "s" : "") << "), Ctrl-C to stop\n";
  const sim::RealtimeSummary s = sim::run_realtime(v, r, stop_requested());
  if (!s.error.empty()) fail_with(s.error);
  nlohmann::json j = {{"ticks", s.ticks},
                      {"seconds", s.seconds},
                      {"rate_hz", s.achieved_rate_hz},
                      {"jitter_p50_us", s.jitter_p50_us},
                      {"jitter_p99_us", s.jitter_p99_us},
                      {"jitter_max_us", s.jitter_max_us},
                      {"overruns", s.overruns},
                      {"threads", o.threads},
                      {"imu_timing", o.imu_timing},
                      {"woken_by_at_end", to_string(s.wake)},
                      {"sample_age_p50_us",
                       s.sample_age_known ? nlohmann::json(s.sample_age_p50_us) : nlohmann::json()},
                      {"sample_age_p99_us",
                       s.sample_age_known ? nlohmann::json(s.sample_age_p99_us) : nlohmann::json()},
                      {"received", s.link.received},
                      {"rejected", s.link.rejected},
                      {"telemetry_sent", s.link.telemetry_sent},
                      {"video_frames_captured", s.camera.captured},
                      {"video_frames_sent", s.video.frames_sent},
                      {"video_frames_dropped", s.video.frames_dropped + s.camera.skipped},
                      {"video_chunks_sent", s.video.chunks_sent},
                      {"video_last_frame_bytes", s.camera.last_bytes}};
  if (o.json) {
    std::cout << j.dump() << "\n";
  } else {
    std::printf(
        "ran %.1f s: %.2f Hz, jitter p50 %u us, p99 %u us, max %u us, %u overruns; link: %u "
        "accepted, %u rejected, %u telemetry sent\n",
        s.seconds, s.achieved_rate_hz, s.jitter_p50_us, s.jitter_p99_us, s.jitter_max_us,
        s.overruns, s.link.received, s.link.rejected, s.link.telemetry_sent);
    if (s.sample_age_known) {
      std::printf("IMU %s: sample age p50 %u us, p99 %u us; loop woken by the %s at the end\n",
                  o.imu_timing.c_str(), s.sample_age_p50_us, s.sample_age_p99_us,
                  to_string(s.wake));
    }
    if (o.camera) {
      std::printf(
          "video: %u frames captured, %u sent (%u chunks), %u dropped; last frame %zu bytes\n",
          s.camera.captured, s.video.frames_sent, s.video.chunks_sent,
          s.video.frames_dropped + s.camera.skipped, s.camera.last_bytes);
    }
  }
}

// --- swiftlet sim replay ---------------------------------------------------------------------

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
  // swiftlet sim: no sub-command runs the drone; `sim replay` replays a motor log.
  CLI::App* sim = group(app, "sim", "the simulator");
  sim->require_subcommand(0, 1);
  auto so = std::make_shared<SimOptions>();
  sim->add_option("--address", so->address, "UDP address to listen on (ip[:port])");
  sim->add_option("--vehicle", so->vehicle, "vehicle file or preset name");
  sim->add_option(
      "--ground", so->ground,
      "send telemetry to this ground station (ip:port) instead of the last authenticated sender");
  sim->add_option("--threads", so->threads, "dual (control on CPU 1, comms on CPU 0) or single")
      ->check(CLI::IsMember({"dual", "single"}));
  sim->add_option("--key", so->key,
                  "link key file (default ~/.config/swiftlet/link.key, created if absent)");
  sim->add_option("--mount", so->mount, "hover or rig")->check(CLI::IsMember({"hover", "rig"}));
  sim->add_option("--telemetry-hz", so->telemetry_hz, "telemetry rate")
      ->check(CLI::Range(1.0f, 200.0f));
  sim->add_option("--duration", so->duration, "stop after S seconds (default: Ctrl-C)")
      ->check(CLI::Range(0.0, 1e7));
  sim->add_option("--comms-load", so->load, "synthetic video-like load on the comms side, bytes/s")
      ->check(CLI::Range(0.0, 1e8));
  sim->add_option("--seed", so->seed, "sensor noise seed");
  sim->add_option("--rate", so->rate_hz, "control loop rate, Hz (default 400)")
      ->check(CLI::Range(100.0f, 2000.0f));
  sim->add_flag("--json", so->json, "print the exit summary as JSON");
  sim->add_option("--imu-timing", so->imu_timing,
                  "what wakes the control loop: timer (the IMU samples on its own clock; default), "
                  "data-ready "
                  "(the IMU's interrupt), at-tick (sampled at the tick, age 0)")
      ->check(CLI::IsMember({"timer", "data-ready", "at-tick"}));
  sim->add_option("--imu-drift-ppm", so->imu_drift_ppm, "the IMU's clock against the timer")
      ->check(CLI::Range(-20000.0, 20000.0));
  sim->add_option("--data-ready-lost", so->data_ready_lost,
                  "data-ready stops after S seconds (the loop falls back to its timer)")
      ->check(CLI::Range(0.0, 1e7));
  sim->add_flag("--camera,!--no-camera", so->camera, "render and stream the camera (default on)");
  sim->add_option("--video-to", so->video_to,
                  "send video here (ip[:port]; default: the ground station's address, port 14651)");
  sim->add_option("--video-quality", so->video_quality, "JPEG quality of the simulated camera")
      ->check(CLI::Range(5, 95));
  sim->add_option("--video-parity", so->video_parity, "erasure-code parity chunks per frame")
      ->check(CLI::Range(0, 8));
  sim->add_option("--video-fps", so->video_fps, "camera frame rate")
      ->check(CLI::Range(1.0f, 60.0f));
  sim->callback(guarded([sim, so] {
    if (sim->get_subcommands().empty()) run_sim(*so);
  }));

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
