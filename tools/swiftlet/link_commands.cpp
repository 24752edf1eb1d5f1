// `swiftlet link ...`: a scriptable ground client for a real or simulated drone.
#include <atomic>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "hmac_authenticator.h"
#include "key_file.h"
#include "monotonic_clock.h"
#include "swiftlet/ground/flight_log.h"
#include "swiftlet/ground/ground_link.h"
#include "swiftlet/ground/json_text.h"
#include "swiftlet/ground/telemetry_json.h"
#include "swiftlet/math/angle.h"
#include "swiftlet/math/euler.h"
#include "swiftlet/params/parameters.h"
#include "udp_socket.h"

namespace swiftlet::cli {

namespace {

std::uint64_t now_us() { return ports::monotonic_us(); }

// --- swiftlet link ---------------------------------------------------------------------------

struct LinkOptions {
  std::string address = "127.0.0.1:14650";
  std::string key;
  double timeout = 2.0;
  std::string name;
  float value = 0.0f;
  std::string script;
  std::string record;
  bool json = false;
};

struct Client {
  ports::PosixUdp udp;
  ports::LinkKey key{};
  std::unique_ptr<ports::HmacAuthenticator> mac;
  std::unique_ptr<ground::GroundLink> link;

  explicit Client(const LinkOptions& o) {
    hal::Endpoint drone;
    if (!ports::parse_endpoint(o.address, 14650, drone))
      fail_with("bad --address '" + o.address + "'");
    std::string error;
    if (!ports::load_key(o.key, false, key, error)) fail_with(error);
    if (!udp.open({0, 0})) fail_with(udp.error());
    mac = std::make_unique<ports::HmacAuthenticator>(key);
    link = std::make_unique<ground::GroundLink>(udp, *mac, drone, ports::host_counter_start());
  }
  // Polls for up to `seconds`, calling `each` every ~10 ms; stops early when it returns true.
  bool wait(double seconds, const std::function<bool()>& done) {
    const std::uint64_t end = now_us() + static_cast<std::uint64_t>(seconds * 1e6);
    while (now_us() < end && !stop_requested().load()) {
      udp.wait_readable(10);
      link->poll(now_us());
      if (done()) return true;
    }
    return false;
  }
  // Says hello and waits for the drone's answer, which names its boot session: commands and
  // requests are only accepted for it (docs/protocol.md, "Sessions").
  void connect(const LinkOptions& o) {
    std::uint64_t next_hello = 0;
    const bool ok = wait(o.timeout, [&] {
      if (now_us() >= next_hello) {  // again every 250 ms: answers are rate-limited
        link->send_heartbeat(now_us());
        next_hello = now_us() + 250'000;
      }
      return link->has_session();
    });
    if (!ok) no_answer(o);
  }
  void no_answer(const LinkOptions& o) {
    const auto& s = link->stats();
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g s", o.timeout);
    fail_with("no answer from " + o.address + " within " + seconds +
              (s.by_reason[static_cast<std::size_t>(link::LinkError::kBadSignature)] > 0
                   ? " (its packets fail the signature check: wrong key?)"
                   : " (is it running, and paired with this key?)"));
  }
};

void print_status(const link::TelemetryMessage& t, bool json) {
  const FlightTelemetry& f = t.flight;
  const EulerZyx e = euler_from_quaternion(f.attitude);
  if (json) {
    std::cout << ground::json_text(ground::telemetry_to_json(t)) << "\n";
    return;
  }
  char battery[48] = "not measured";
  if (t.port.battery_cells > 0) {
    std::snprintf(battery, sizeof battery, "%.2f V (%uS, %s)",
                  static_cast<double>(t.port.battery_v), t.port.battery_cells,
                  to_string(t.port.battery_level));
  }
  std::printf(
      "%s%s%s  roll %.1f  pitch %.1f  yaw %.1f deg  loop %.1f Hz (jitter p99 %u us)  "
      "battery %s  rejected %u\n",
      to_string(f.state), f.state == FlightState::kDisarmed ? ", refusal: " : "",
      f.state == FlightState::kDisarmed ? to_string(f.arm_refusal) : "", rad_to_deg(e.roll),
      rad_to_deg(e.pitch), rad_to_deg(e.yaw), f.loop.rate_hz, f.loop.jitter_p99_us, battery,
      t.link.rejected);
}

void run_status(const LinkOptions& o) {
  Client c(o);
  c.link->send_heartbeat(now_us());  // proves the key: the drone then sends telemetry here
  if (!c.wait(o.timeout, [&] { return c.link->has_telemetry(); })) c.no_answer(o);
  print_status(c.link->telemetry(), o.json);
}

void print_params(const std::vector<link::ParamValueMessage>& values, bool json) {
  nlohmann::json all = nlohmann::json::array();
  for (const auto& v : values) {
    if (json) {
      all.push_back({{"name", v.name}, {"value", v.value}, {"result", to_string(v.result)}});
    } else if (v.result == ParamError::kOk) {
      std::printf("%-22s %g\n", v.name, static_cast<double>(v.value));
    } else {
      std::printf("%-22s %g  (%s)\n", v.name, static_cast<double>(v.value), to_string(v.result));
    }
  }
  if (json) std::cout << ground::json_text(all) << "\n";  // names come from the drone
}

void run_param(const LinkOptions& o, const std::string& action) {
  Client c(o);
  c.connect(o);
  const std::uint64_t t = now_us();
  const bool sent = action == "get"   ? c.link->get_param(o.name.c_str(), t)
                    : action == "set" ? c.link->set_param(o.name.c_str(), o.value, t)
                                      : c.link->list_params(t);
  if (!sent && c.link->stats().send_failures > 0) fail_with("could not send to " + o.address);
  if (!sent) {
    fail_with("'" + o.name + "': parameter names are at most " +
              std::to_string(link::kMaxNameLength) +
              " characters (swiftlet link param list shows them)");
  }
  std::vector<link::ParamValueMessage> got;
  const std::size_t want = action == "list" ? static_cast<std::size_t>(kParamCount) : 1;
  c.wait(o.timeout, [&] {
    for (auto& v : c.link->take_param_values()) got.push_back(v);
    return got.size() >= want;
  });
  if (got.empty()) c.no_answer(o);
  print_params(got, o.json);
  for (const auto& v : got) {
    if (v.result != ParamError::kOk) throw CLI::RuntimeError(1);
  }
}

struct ScriptRow {
  double t;
  link::CommandMessage c;
};

std::vector<ScriptRow> load_script(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail_with(path + ": cannot open script");
  std::string line;
  std::getline(in, line);
  if (line.rfind("t,throttle,roll,pitch,yaw,arm,mode", 0) != 0) {
    fail_with(path + ":1: header must be t,throttle,roll,pitch,yaw,arm,mode");
  }
  std::vector<ScriptRow> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    ScriptRow r{};
    char sep = 0;
    int arm = 0;
    std::string mode;
    if (!(f >> r.t >> sep >> r.c.throttle >> sep >> r.c.roll >> sep >> r.c.pitch >> sep >>
          r.c.yaw >> sep >> arm >> sep) ||
        !std::getline(f, mode)) {
      fail_with(path + ":" + std::to_string(n) + ": expected t,throttle,roll,pitch,yaw,arm,mode");
    }
    if (r.c.throttle < 0 || r.c.throttle > 1 || std::abs(r.c.roll) > 1 || std::abs(r.c.pitch) > 1 ||
        std::abs(r.c.yaw) > 1 || (arm != 0 && arm != 1) || (mode != "angle" && mode != "rate") ||
        (!rows.empty() && r.t < rows.back().t)) {
      fail_with(path + ":" + std::to_string(n) +
                ": value out of range (sticks -1..1, throttle 0..1, arm 0/1, mode angle/rate, t "
                "increasing)");
    }
    r.c.arm = arm == 1;
    r.c.mode = mode == "rate" ? FlightMode::kRate : FlightMode::kAngle;
    rows.push_back(r);
  }
  if (rows.empty()) fail_with(path + ": no rows");
  return rows;
}

// Telemetry to CSV in the flight-log format (docs/flight-log.md, the page's too): every
// snapshot that arrived since the recording started (the link keeps each one, not only the
// newest), time from 0 at that start, by arrival.
struct TelemetryRecorder {
  std::ofstream file;
  std::uint64_t start_us = 0;
  TelemetryRecorder(const std::string& path, std::uint64_t start) : start_us(start) {
    if (path.empty()) return;
    file.open(path);
    if (!file) fail_with(path + ": cannot write");
    file << ground::flight_log_header() << '\n';
  }
  void add(ground::GroundLink& link) {
    for (const ground::ReceivedTelemetry& r : link.take_telemetry()) {
      if (!file || r.received_us < start_us) continue;
      file << ground::flight_log_row(static_cast<double>(r.received_us - start_us) * 1e-6,
                                     r.message)
           << '\n';
    }
  }
};

void run_record(const LinkOptions& o) {
  Client c(o);
  stop_on_signals();
  const std::uint64_t start = now_us();
  TelemetryRecorder rec(o.record, start);
  std::uint64_t next_heartbeat = start;
  while (!stop_requested().load() &&
         now_us() - start < static_cast<std::uint64_t>(o.value * 1e6f)) {
    if (now_us() >= next_heartbeat) {  // proves the key so the drone sends telemetry here
      c.link->send_heartbeat(now_us());
      next_heartbeat += 500'000;
    }
    c.udp.wait_readable(5);
    c.link->poll(now_us());
    rec.add(*c.link);
  }
  if (!c.link->has_telemetry()) c.no_answer(o);
  std::cerr << "recorded " << c.link->stats().telemetry << " telemetry packets to " << o.record
            << "\n";
}

void run_fly(const LinkOptions& o, const std::vector<ScriptRow>& script) {
  Client c(o);
  c.connect(o);
  stop_on_signals();
  const std::uint64_t start = now_us();
  TelemetryRecorder rec(o.record, start);
  std::size_t row = 0;
  const double end_t = script.back().t;
  std::uint64_t next_send = start;
  while (!stop_requested().load()) {
    const double t = static_cast<double>(now_us() - start) * 1e-6;
    if (t > end_t) break;
    while (row + 1 < script.size() && script[row + 1].t <= t) ++row;
    if (now_us() >= next_send) {  // 50 Hz of commands, like a transmitter
      c.link->send_command(script[row].c, now_us());
      next_send += 20000;
    }
    c.udp.wait_readable(2);
    c.link->poll(now_us());
    for (const auto& text : c.link->take_status_texts())
      std::cerr << "drone: " << text.text << "\n";
    rec.add(*c.link);
  }
  if (!c.link->has_telemetry()) c.no_answer(o);
  print_status(c.link->telemetry(), o.json);
  if (stop_requested().load()) {  // Ctrl-C: the script did not run to its end
    std::cerr
        << "swiftlet link fly: interrupted; commands stopped, the drone's failsafe takes over\n";
    throw CLI::RuntimeError(130);
  }
}

}  // namespace

void add_link_commands(CLI::App& app) {
  CLI::App* link = group(app, "link", "talk to a drone (real or `swiftlet sim`)");
  auto lo = std::make_shared<LinkOptions>();
  auto common = [lo](CLI::App* c) {
    c->add_option("--address", lo->address, "drone address (ip[:port], default 127.0.0.1:14650)");
    c->add_option("--key", lo->key, "link key file");
    c->add_option("--timeout", lo->timeout, "seconds to wait for an answer")
        ->check(CLI::Range(0.1, 60.0));
    c->add_flag("--json", lo->json, "JSON output");
  };
  auto* status = link->add_subcommand("status", "state, attitude and loop rate");
  common(status);
  status->callback([lo] { run_status(*lo); });
  auto* param = link->add_subcommand("param", "parameters");
  param->require_subcommand(1);
  auto* get = param->add_subcommand("get", "read one parameter");
  common(get);
  get->add_option("name", lo->name)->required();
  get->callback([lo] { run_param(*lo, "get"); });
  auto* set = param->add_subcommand("set", "write one parameter (read back)");
  common(set);
  set->add_option("name", lo->name)->required();
  set->add_option("value", lo->value)->required();
  set->callback([lo] { run_param(*lo, "set"); });
  auto* list = param->add_subcommand("list", "every parameter and its value");
  common(list);
  list->callback([lo] { run_param(*lo, "list"); });
  auto* fly = link->add_subcommand("fly", "fly a set-point script, recording telemetry");
  common(fly);
  fly->add_option("--script", lo->script, "CSV t,throttle,roll,pitch,yaw,arm,mode")->required();
  fly->add_option("--record", lo->record, "telemetry CSV");
  fly->callback([lo] { run_fly(*lo, load_script(lo->script)); });
  auto* record = link->add_subcommand("record", "record telemetry to CSV without sending commands");
  common(record);
  record->add_option("--out", lo->record, "telemetry CSV")->required();
  record->add_option("--seconds", lo->value, "how long")
      ->required()
      ->check(CLI::Range(0.1f, 86400.0f));
  record->callback([lo] { run_record(*lo); });
  for (const char* which : {"arm", "disarm"}) {
    auto* cmd = link->add_subcommand(
        which,
        std::string(which) + ", then stop sending (the drone's failsafe lands an armed drone)");
    common(cmd);
    const bool arming = std::string(which) == "arm";
    cmd->callback([lo, arming] {
      link::CommandMessage off, on;
      on.arm = true;
      std::vector<ScriptRow> s = arming ? std::vector<ScriptRow>{{0.0, off}, {0.3, on}, {1.5, on}}
                                        : std::vector<ScriptRow>{{0.0, off}, {1.0, off}};
      run_fly(*lo, s);
    });
  }
}

}  // namespace swiftlet::cli
