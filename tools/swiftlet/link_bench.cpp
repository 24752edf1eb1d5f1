// `swiftlet bench link`: the link's measurements over loopback, all in one process so one clock
// times both ends: command-to-motor latency, telemetry rate, and the seed paper's "loop rate over
// iterations, single vs dual core" experiment (control-loop jitter with telemetry at 200 Hz and
// a synthetic 25 FPS x 20 KB video load on the comms side).
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "hmac_authenticator.h"
#include "host_thread.h"
#include "key_file.h"
#include "monotonic_clock.h"
#include "swiftlet/ground/ground_link.h"
#include "swiftlet/sim/realtime_drone.h"
#include "swiftlet/sim/response_metrics.h"
#include "udp_socket.h"

namespace swiftlet::cli {

namespace {

struct Options {
  double seconds = 10.0;
  bool json = false;
  std::string out;
  std::string vehicle = "micro_s3_cam";
  bool skip_jitter = false;
};

struct Run {
  sim::RealtimeSummary drone;
  std::vector<std::uint64_t> latency_us;
  std::uint32_t telemetry = 0;
};

// Flies the simulated drone in real time while a client sends commands at `command_hz`.
Run fly(const sim::Vehicle& v, const std::string& key_path, std::uint16_t port, bool dual,
        float telemetry_hz, double load, double seconds, double command_hz, bool keep_series) {
  constexpr std::size_t kSlots = 1 << 16;
  auto sent_ns = std::make_unique<std::uint64_t[]>(kSlots);
  auto first_used_ns = std::make_unique<std::atomic<std::uint64_t>[]>(kSlots);
  for (std::size_t i = 0; i < kSlots; ++i) first_used_ns[i].store(0);

  sim::RealtimeOptions r;
  r.bind = {0x7f000001, port};
  r.dual_threads = dual;
  r.telemetry_hz = telemetry_hz;
  r.duration_s = seconds + 0.5;
  r.key_path = key_path;
  r.comms_load_bytes_per_s = load;
  r.keep_jitter_series = keep_series;
  std::atomic<bool> ready{false}, stop{false};
  r.ready = &ready;
  std::uint32_t last_seen = 0;
  r.on_tick = [&](std::uint32_t seq, std::uint64_t now) {
    if (seq != last_seen) {  // the first tick that flies this command
      last_seen = seq;
      std::uint64_t expected = 0;
      first_used_ns[seq % kSlots].compare_exchange_strong(expected, now);
    }
  };
  Run out;
  std::thread drone([&] { out.drone = sim::run_realtime(v, r, stop); });
  while (!ready.load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));

  // The client stands in for a ground station on another machine: keep it off the control CPU.
  ports::pin_to_cpu(0);
  ports::LinkKey key{};
  std::string error;
  ports::load_key(key_path, false, key, error);
  ports::PosixUdp udp;
  udp.open({0x7f000001, 0});
  ports::HmacAuthenticator mac(key);
  ground::GroundLink client(udp, mac, r.bind, ports::host_counter_start());
  client.set_wants_video(true);  // the synthetic comms load comes here, as video would
  const std::uint64_t start = ports::monotonic_ns();
  client.send_heartbeat(start / 1000);  // hello: the drone answers with its session
  const auto period = static_cast<std::uint64_t>(1e9 / command_hz);
  std::uint64_t next = start;
  std::uint32_t sequence = 0;  // of the newest command sent
  std::uint64_t telemetry_from = 0;
  while (ports::monotonic_ns() < start + static_cast<std::uint64_t>(seconds * 1e9)) {
    const std::uint64_t now = ports::monotonic_ns();
    if (now >= next) {
      link::CommandMessage c;  // disarmed, centred: only the timing matters here
      const std::uint64_t stamp = ports::monotonic_ns();
      if (client.send_command(c, now / 1000)) {
        sequence = client.last_sequence();
        sent_ns[sequence % kSlots] = stamp;
      }
      next += period;
    }
    udp.wait_readable(1);
    client.poll(ports::monotonic_us());
    if (telemetry_from == 0 && now > start + 1'000'000'000ull)
      telemetry_from = client.stats().telemetry;
  }
  out.telemetry = client.stats().telemetry - static_cast<std::uint32_t>(telemetry_from);
  drone.join();
  for (std::uint32_t s = 1; s <= sequence && s < kSlots; ++s) {
    const std::uint64_t used = first_used_ns[s].load();
    if (sent_ns[s] != 0 && used > sent_ns[s]) out.latency_us.push_back((used - sent_ns[s]) / 1000);
  }
  return out;
}

void run(const Options& o) {
  const sim::Vehicle v = sim::load_vehicle(sim::preset_path(o.vehicle));
  const std::string dir =
      std::filesystem::temp_directory_path() / ("swiftlet-bench-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string key = dir + "/key";
  ports::LinkKey k{};
  std::string error;
  if (!ports::load_key(key, true, k, error)) fail_with(error);
  const auto port = static_cast<std::uint16_t>(30000 + getpid() % 20000);

  // 1. Latency and telemetry rate: commands at 100 Hz, telemetry at 50 Hz, dual threads.
  const Run lat = fly(v, key, port, true, 50.0f, 0.0, o.seconds, 100.0, false);
  const double telemetry_hz = lat.telemetry / (o.seconds - 1.0);
  nlohmann::json j;
  j["latency_us"] = {{"p50", sim::nearest_rank(lat.latency_us, 0.5)},
                     {"p99", sim::nearest_rank(lat.latency_us, 0.99)},
                     {"max", sim::nearest_rank(lat.latency_us, 1.0)},
                     {"samples", lat.latency_us.size()}};
  j["telemetry_hz"] = telemetry_hz;

  // 2. Jitter: dual vs single, with and without telemetry at 200 Hz + 25 FPS x 20 KB of video.
  struct Case {
    const char* name;
    bool dual;
    bool loaded;
  };
  const Case cases[] = {{"dual", true, false},
                        {"single", false, false},
                        {"dual_loaded", true, true},
                        {"single_loaded", false, true}};
  std::vector<std::pair<std::string, sim::RealtimeSummary>> results;
  for (const Case& c : cases) {
    if (o.skip_jitter) break;
    const Run r = fly(v, key, static_cast<std::uint16_t>(port + 1 + results.size()), c.dual,
                      c.loaded ? 200.0f : 50.0f, c.loaded ? 500'000.0 : 0.0, o.seconds, 50.0, true);
    j["jitter"][c.name] = {{"p50_us", r.drone.jitter_p50_us},
                           {"p99_us", r.drone.jitter_p99_us},
                           {"max_us", r.drone.jitter_max_us},
                           {"rate_hz", r.drone.achieved_rate_hz},
                           {"overruns", r.drone.overruns}};
    results.emplace_back(c.name, r.drone);
  }
  if (!o.out.empty() && !results.empty()) {
    std::filesystem::create_directories(o.out);
    std::ofstream csv(o.out + "/jitter.csv");
    csv << "tick";
    for (const auto& [name, s] : results) csv << ',' << name;
    csv << '\n';
    std::size_t n = 0;
    for (const auto& r : results) n = std::max(n, r.second.jitter_series.size());
    for (std::size_t i = 0; i < n; ++i) {
      csv << i;
      for (const auto& [name, s] : results)
        csv << ',' << (i < s.jitter_series.size() ? std::to_string(s.jitter_series[i]) : "");
      csv << '\n';
    }
    csv.close();
    std::ofstream gp(o.out + "/jitter.gp");
    gp << "set terminal pngcairo size 1000,500 noenhanced\nset output '" << o.out
       << "/jitter.png'\n"
       << "set datafile separator ','\nset key top right\nset grid\nset logscale y\nset yrange "
          "[1:*]\n"
       << "set xlabel 'control iteration'\nset ylabel '|period - 2500 us| (us)'\n"
       << "set title 'loop jitter with telemetry 200 Hz + 25 FPS x 20 KB video load'\n"
       << "plot '" << o.out
       << "/jitter.csv' using 1:($4+1) with points pt 7 ps 0.5 lc rgb '#1f77b4' title 'dual "
          "(control on CPU 1)', "
       << "'' using 1:($5+1) with points pt 7 ps 0.5 lc rgb '#d62728' title 'single thread'\n";
    gp.close();
    if (std::system(("gnuplot '" + o.out + "/jitter.gp' 2>/dev/null").c_str()) != 0) {
      std::cerr << "note: gnuplot missing or failed; no plot\n";
    }
    std::ofstream(o.out + "/summary.json") << j.dump(2) << '\n';
  }
  std::filesystem::remove_all(dir);
  if (o.json) {
    std::cout << j.dump() << '\n';
    return;
  }
  std::printf(
      "command -> motors latency over loopback: p50 %llu us, p99 %llu us, max %llu us (%zu "
      "commands)\n",
      static_cast<unsigned long long>(sim::nearest_rank(lat.latency_us, 0.5)),
      static_cast<unsigned long long>(sim::nearest_rank(lat.latency_us, 0.99)),
      static_cast<unsigned long long>(sim::nearest_rank(lat.latency_us, 1.0)),
      lat.latency_us.size());
  std::printf("telemetry: %.2f Hz (target 50)\n", telemetry_hz);
  std::printf(
      "| control loop | rate Hz | jitter p50 us | p99 us | max us | overruns "
      "|\n|---|---|---|---|---|---|\n");
  for (const auto& [name, s] : results) {
    std::printf("| %s | %.2f | %u | %u | %u | %u |\n", name.c_str(), s.achieved_rate_hz,
                s.jitter_p50_us, s.jitter_p99_us, s.jitter_max_us, s.overruns);
  }
}

}  // namespace

void add_link_bench_command(CLI::App& app) {
  CLI::App* bench = group(app, "bench", "benchmarks");
  auto o = std::make_shared<Options>();
  auto* cmd =
      bench->add_subcommand("link", "link latency, telemetry rate and loop jitter dual vs single");
  cmd->add_option("--seconds", o->seconds, "seconds per run (5 runs)")
      ->check(CLI::Range(2.0, 600.0));
  cmd->add_option("--out", o->out, "directory for jitter.csv, jitter.png and summary.json");
  cmd->add_option("--vehicle", o->vehicle, "vehicle file or preset name");
  cmd->add_flag("--json", o->json, "print the summary as JSON");
  cmd->add_flag("--skip-jitter", o->skip_jitter, "only latency and telemetry rate (one run)");
  cmd->callback([o] { run(*o); });
}

}  // namespace swiftlet::cli
