// The simulated drone on the network, in real time (a few seconds each).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "hmac_authenticator.h"
#include "key_file.h"
#include "monotonic_clock.h"
#include "swiftlet/ground/ground_link.h"
#include "swiftlet/math/angle.h"
#include "swiftlet/sim/random.h"
#include "swiftlet/sim/realtime_drone.h"
#include "udp_socket.h"

namespace swiftlet::sim {
namespace {

// A fresh link key in its own temporary directory; returns the key file's path.
std::string fresh_key(const std::string& name, ports::LinkKey& key) {
  const std::string dir = ::testing::TempDir() + name;
  std::filesystem::create_directories(dir);
  std::string path = dir + "/key";
  std::filesystem::remove(path);
  std::string error;
  EXPECT_TRUE(ports::load_key(path, true, key, error)) << error;
  return path;
}

// Hello, then the drone's answer naming its boot session: only then are commands accepted.
bool connect(ground::GroundLink& client, ports::PosixUdp& udp) {
  for (int i = 0; i < 300 && !client.has_session(); ++i) {
    if (i % 25 == 0) client.send_heartbeat(ports::monotonic_ns() / 1000);  // again every 250 ms
    udp.wait_readable(10);
    client.poll(ports::monotonic_ns() / 1000);
  }
  return client.has_session();
}

// A flood of garbage datagrams at the drone's port while a ground station keeps commanding:
// the control loop keeps >= 99 % of its rate, every garbage packet is rejected and counted, and
// the real commands still arrive.
TEST(Realtime, GarbageFloodDoesNotSlowTheControlLoop) {
  ports::LinkKey key{};
  const std::string key_path = fresh_key("swiftlet_flood", key);

  RealtimeOptions o;
  o.bind = {0x7f000001, static_cast<std::uint16_t>(40000 + getpid() % 10000)};
  o.duration_s = 4.0;
  o.key_path = key_path;
  std::atomic<bool> ready{false}, stop{false};
  o.ready = &ready;
  RealtimeSummary s;
  std::thread drone([&] { s = run_realtime(load_vehicle(preset_path("micro_s3_cam")), o, stop); });
  while (!ready.load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));

  std::atomic<bool> flooding{true};
  std::atomic<std::uint64_t> garbage_sent{0};
  std::thread flood([&] {
    ports::PosixUdp udp;
    ASSERT_TRUE(udp.open({0x7f000001, 0}));
    std::uint8_t junk[300];
    std::uint32_t x = 12345;
    while (flooding.load()) {
      for (std::uint8_t& b : junk)
        b = static_cast<std::uint8_t>((x = x * 1664525u + 1013904223u) >> 24);
      junk[0] = 'S';
      junk[1] = 'W';  // half of them get past the magic check
      if (udp.send(o.bind, junk, 16 + (x % 200))) garbage_sent.fetch_add(1);
    }
  });
  ports::PosixUdp udp;
  ASSERT_TRUE(udp.open({0x7f000001, 0}));
  const ports::HmacAuthenticator mac(key);
  ground::GroundLink client(udp, mac, o.bind, ports::host_counter_start());
  ASSERT_TRUE(connect(client, udp));
  for (int i = 0; i < 150; ++i) {  // 3 s of commands at 50 Hz
    client.send_command(link::CommandMessage{}, ports::monotonic_ns() / 1000);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    client.poll(ports::monotonic_ns() / 1000);
  }
  flooding.store(false);
  flood.join();
  drone.join();
  ASSERT_TRUE(s.error.empty()) << s.error;
  EXPECT_GE(s.achieved_rate_hz, 0.99 * 400.0);
  EXPECT_GT(s.link.rejected, 1000u);
  // Most real commands still get through; under a flood the kernel drops some datagrams at the
  // socket (a flood thread competes with the comms thread for a core), which the link tolerates.
  EXPECT_GE(s.link.received, 75u);
  EXPECT_GT(client.stats().telemetry, 100u);
  std::filesystem::remove_all(std::filesystem::path(key_path).parent_path());
}

// A relay between ground station and drone that can cut the link: what a Wi-Fi dropout does.
struct Relay {
  ports::PosixUdp socket;
  hal::Endpoint drone, client;
  std::atomic<bool> cut{false}, running{true};
  std::mutex recorded_mutex;
  std::vector<std::vector<std::uint8_t>> recorded;  // every datagram the client sent
  std::thread thread;

  explicit Relay(const hal::Endpoint& to_drone) : drone(to_drone) {
    EXPECT_TRUE(socket.open({0x7f000001, 0}));
    thread = std::thread([this] {
      std::uint8_t buf[link::kMaxPacket + 1];
      hal::Endpoint from;
      while (running.load()) {
        if (!socket.wait_readable(2)) continue;
        std::size_t n;
        while ((n = socket.receive(buf, sizeof buf - 1, from)) != hal::kNoDatagram) {
          if (cut.load()) continue;
          if (from == drone) {
            if (client.valid()) socket.send(client, buf, n);
          } else {
            client = from;
            {
              const std::lock_guard<std::mutex> lock(recorded_mutex);
              recorded.emplace_back(buf, buf + n);
            }
            socket.send(drone, buf, n);
          }
        }
      }
    });
  }
  ~Relay() {
    running.store(false);
    thread.join();
  }
};

// Link loss at a random moment of a real-time hover, through a UDP relay: the drone enters
// failsafe 0.5 s later, levels, descends, lands and disarms upright. Three seeds (each a real
// 10-15 s flight); the lockstep test in closed_loop_test.cpp covers twenty.
TEST(Realtime, LinkCutByARelayEndsLandedAndUpright) {
  ports::LinkKey key{};
  const std::string key_path = fresh_key("swiftlet_relay", key);
  const Vehicle v = load_vehicle(preset_path("micro_s3_cam"));
  const float hover_stick =
      (std::sqrt(v.mass * 9.80665f / (4.0f * v.thrust_coefficient)) / v.omega_max - 0.05f) / 0.95f;

  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    RealtimeOptions o;
    o.bind = {0x7f000001, static_cast<std::uint16_t>(
                              41000 + static_cast<std::uint64_t>(getpid() % 10000) + seed)};
    o.duration_s = 40.0;
    o.key_path = key_path;
    o.sim.seed = seed;
    std::atomic<bool> ready{false}, stop{false};
    std::atomic<float> z{0.0f}, vz{0.0f}, tilt{0.0f};
    std::atomic<int> state{0};
    std::atomic<bool> on_ground{true};
    o.ready = &ready;
    o.observe = [&](const Simulation& s) {
      z.store(s.model().state().position.z);
      vz.store(s.model().state().velocity.z);
      tilt.store(rad_to_deg(tilt_angle(s.model().state().attitude)));
      state.store(static_cast<int>(s.controller().state()));
      on_ground.store(s.model().on_ground());
    };
    RealtimeSummary summary;
    std::thread drone([&] { summary = run_realtime(v, o, stop); });
    while (!ready.load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    Relay relay(o.bind);
    ports::PosixUdp udp;
    ASSERT_TRUE(udp.open({0x7f000001, 0}));
    const ports::HmacAuthenticator mac(key);
    ground::GroundLink client(udp, mac, relay.socket.local(), ports::host_counter_start());
    ASSERT_TRUE(connect(client, udp)) << "seed " << seed;

    Random rng(seed, 7);
    const double cut_after = 4.0 + 3.0 * static_cast<double>(rng.uniform());  // s of flight
    link::CommandMessage c;
    const std::uint64_t start = ports::monotonic_ns();
    auto seconds = [&] { return static_cast<double>(ports::monotonic_ns() - start) * 1e-9; };
    while (seconds() < 1.6 + cut_after) {  // arm switch off 1.2 s, on with throttle down, fly
      const double t = seconds();
      c.arm = t > 1.2;
      c.throttle = t < 1.5 ? 0.0f
                           : std::clamp(hover_stick + 0.3f * (z.load() + 1.5f) + 0.2f * vz.load(),
                                        0.0f, 1.0f);
      client.send_command(c, ports::monotonic_ns() / 1000);
      client.poll(ports::monotonic_ns() / 1000);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ASSERT_EQ(state.load(), static_cast<int>(FlightState::kArmed)) << "seed " << seed;
    ASSERT_FALSE(on_ground.load()) << "seed " << seed;
    relay.cut.store(true);
    const double cut_at = seconds();
    double failsafe_at = -1.0;
    float worst_tilt = 0.0f;
    while (seconds() < cut_at + 30.0 && state.load() != static_cast<int>(FlightState::kDisarmed)) {
      if (failsafe_at < 0 && state.load() == static_cast<int>(FlightState::kFailsafe))
        failsafe_at = seconds();
      if (failsafe_at > 0 && seconds() > failsafe_at + 0.5 && !on_ground.load()) {
        worst_tilt = std::max(worst_tilt, tilt.load());
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    stop.store(true);
    drone.join();
    EXPECT_GT(failsafe_at - cut_at, 0.4) << "seed " << seed;
    EXPECT_LT(failsafe_at - cut_at, 0.7) << "seed " << seed;  // 0.5 s timeout + scheduling
    EXPECT_LT(worst_tilt, 3.0f) << "seed " << seed;
    EXPECT_EQ(state.load(), static_cast<int>(FlightState::kDisarmed)) << "seed " << seed;
    EXPECT_TRUE(on_ground.load()) << "seed " << seed;
    EXPECT_LT(tilt.load(), 1.0f) << "seed " << seed;
  }
  std::filesystem::remove_all(std::filesystem::path(key_path).parent_path());
}

// Issue 14: the page flying, `swiftlet link status` and `swiftlet link record` at once, and a
// second script trying to fly. The pilot keeps flying with nothing of it rejected, the
// onlookers get telemetry, and the would-be pilot is told why its commands are ignored.
TEST(Realtime, SeveralGroundProgramsAtOnceThePilotKeepsFlying) {
  ports::LinkKey key{};
  const std::string key_path = fresh_key("swiftlet_multi", key);
  RealtimeOptions o;
  o.bind = {0x7f000001, static_cast<std::uint16_t>(45000 + getpid() % 10000)};
  o.duration_s = 8.0;
  o.key_path = key_path;
  o.camera = false;
  std::atomic<bool> ready{false}, stop{false};
  std::atomic<int> state{0};
  o.ready = &ready;
  o.observe = [&](const Simulation& s) { state.store(static_cast<int>(s.controller().state())); };
  RealtimeSummary summary;
  std::thread drone(
      [&] { summary = run_realtime(load_vehicle(preset_path("micro_s3_cam")), o, stop); });
  while (!ready.load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const ports::HmacAuthenticator mac(key);

  struct Program {
    ports::PosixUdp udp;
    std::unique_ptr<ground::GroundLink> link;
  };
  auto start_program = [&](Program& p) {
    ASSERT_TRUE(p.udp.open({0x7f000001, 0}));
    p.link = std::make_unique<ground::GroundLink>(p.udp, mac, o.bind, ports::host_counter_start());
    ASSERT_TRUE(connect(*p.link, p.udp));
  };
  Program page, status, recorder, intruder;
  start_program(page);
  link::CommandMessage c;
  const std::uint64_t t0 = ports::monotonic_ns();
  auto seconds = [&] { return static_cast<double>(ports::monotonic_ns() - t0) * 1e-9; };
  bool others_started = false;
  std::uint32_t recorded_at_start = 0;
  std::vector<std::string> intruder_heard;
  while (seconds() < 6.0) {
    const double t = seconds();
    c.arm = t > 1.2;  // arm switch off first, then on with the throttle down: it arms
    c.throttle = 0.0f;
    page.link->send_command(c, ports::monotonic_ns() / 1000);
    if (t > 2.0 && !others_started) {  // armed: now the others join
      others_started = true;
      start_program(status);
      start_program(recorder);
      start_program(intruder);
      recorded_at_start = recorder.link->stats().telemetry;
    }
    if (others_started) {
      link::CommandMessage hijack;
      hijack.kill = false;
      hijack.arm = false;  // would disarm the drone if it were obeyed
      intruder.link->send_command(hijack, ports::monotonic_ns() / 1000);
      if (static_cast<int>(t * 50) % 25 == 0)
        recorder.link->send_heartbeat(ports::monotonic_ns() / 1000);
      for (Program* p : {&status, &recorder, &intruder})
        p->link->poll(ports::monotonic_ns() / 1000);
      for (const auto& text : intruder.link->take_status_texts())
        intruder_heard.emplace_back(text.text);
      EXPECT_NE(state.load(), static_cast<int>(FlightState::kDisarmed)) << "at " << t << " s";
    }
    page.link->poll(ports::monotonic_ns() / 1000);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const bool page_is_pilot = page.link->is_pilot();
  const link::TelemetryMessage page_view = page.link->telemetry();
  stop.store(true);
  drone.join();
  ASSERT_TRUE(summary.error.empty()) << summary.error;
  EXPECT_EQ(static_cast<FlightState>(page_view.flight.state), FlightState::kArmed);
  EXPECT_TRUE(page_is_pilot);
  EXPECT_EQ(summary.link.rejected, 0u);  // nobody's datagrams refused: one window each
  EXPECT_GE(summary.link.hellos, 4u);
  EXPECT_GT(summary.link.commands_not_pilot, 100u);
  EXPECT_EQ(summary.link.pilot_changes, 1u);
  EXPECT_TRUE(status.link->has_telemetry());
  EXPECT_GT(recorder.link->stats().telemetry - recorded_at_start, 150u);  // ~4 s at 50 Hz
  EXPECT_EQ(page.link->stats().rejected, 0u);
  bool told = false;
  for (const std::string& text : intruder_heard) told = told || text.rfind("not the pilot", 0) == 0;
  EXPECT_TRUE(told) << "the intruder was not told why its commands are ignored";
  std::filesystem::remove_all(std::filesystem::path(key_path).parent_path());
}

// Parameters through the real link and the drone's own task bodies: ctl.rate_hz, boot-only, is
// stored for the next start when disarmed and refused with the reason once armed; the loop keeps
// the rate it started with throughout; an ordinary gain changes in flight.
TEST(Realtime, BootOnlyParameterWaitsForTheNextStartAndIsRefusedArmed) {
  ports::LinkKey key{};
  const std::string key_path = fresh_key("swiftlet_boot_only", key);
  RealtimeOptions o;
  o.bind = {0x7f000001, static_cast<std::uint16_t>(35000 + getpid() % 5000)};
  o.duration_s = 6.0;
  o.key_path = key_path;
  std::atomic<bool> ready{false}, stop{false};
  std::atomic<int> state{0};
  std::atomic<float> running_rate{0.0f};
  o.ready = &ready;
  o.observe = [&](const Simulation& s) {
    state.store(static_cast<int>(s.controller().state()));
    running_rate.store(s.controller().parameters().get(ParamId::kCtlRateHz));
  };
  RealtimeSummary summary;
  std::thread drone(
      [&] { summary = run_realtime(load_vehicle(preset_path("micro_s3_cam")), o, stop); });
  while (!ready.load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ports::PosixUdp udp;
  ASSERT_TRUE(udp.open({0x7f000001, 0}));
  const ports::HmacAuthenticator mac(key);
  ground::GroundLink client(udp, mac, o.bind, ports::host_counter_start());
  ASSERT_TRUE(connect(client, udp));
  std::vector<link::ParamValueMessage> answers;
  const std::uint64_t t0 = ports::monotonic_ns();
  auto seconds = [&] { return static_cast<double>(ports::monotonic_ns() - t0) * 1e-9; };
  bool asked_disarmed = false, asked_armed = false;
  link::CommandMessage c;
  while (seconds() < 4.5) {
    const double t = seconds();
    const std::uint64_t now = ports::monotonic_ns() / 1000;
    if (!asked_disarmed && t > 0.3) {
      asked_disarmed = client.set_param("ctl.rate_hz", 800.0f, now);
    }
    c.arm = t > 1.2;
    client.send_command(c, now);
    if (!asked_armed && state.load() == static_cast<int>(FlightState::kArmed) && t > 2.5) {
      asked_armed = client.set_param("ctl.rate_hz", 600.0f, now) &&
                    client.set_param("ang.roll.kp", 4.5f, now);
    }
    udp.wait_readable(20);
    client.poll(ports::monotonic_ns() / 1000);
    for (const auto& v : client.take_param_values()) answers.push_back(v);
  }
  stop.store(true);
  drone.join();
  ASSERT_TRUE(summary.error.empty()) << summary.error;
  ASSERT_TRUE(asked_armed) << "never armed";
  ASSERT_EQ(answers.size(), 3u);
  EXPECT_STREQ(answers[0].name, "ctl.rate_hz");
  EXPECT_EQ(answers[0].result, ParamError::kOk);
  EXPECT_TRUE(answers[0].boot_only);
  EXPECT_EQ(answers[0].value, 800.0f);  // stored for the next start
  EXPECT_EQ(answers[0].running, 400.0f);
  EXPECT_EQ(answers[1].result, ParamError::kBootOnlyArmed);
  EXPECT_EQ(answers[1].value, 800.0f);  // unchanged
  EXPECT_STREQ(answers[2].name, "ang.roll.kp");
  EXPECT_EQ(answers[2].result, ParamError::kOk);
  EXPECT_EQ(answers[2].running, 4.5f);
  EXPECT_EQ(running_rate.load(), 400.0f);
  // ticks / wall time over the run, start and stop included: near 400, far from a doubled loop.
  EXPECT_NEAR(summary.achieved_rate_hz, 400.0, 20.0);
  std::filesystem::remove_all(std::filesystem::path(key_path).parent_path());
}

// The control thread woken by the simulated IMU's data-ready against the timer, in real time:
// the sample is far fresher, and when data-ready stops the loop carries on on its timer.
TEST(Realtime, DataReadyWakeKeepsTheSampleFreshAndFallsBackWhenItStops) {
  ports::LinkKey key{};
  const std::string key_path = fresh_key("swiftlet_data_ready", key);
  auto run = [&](sim::ImuTiming timing, double lost_s) {
    RealtimeOptions o;
    o.bind = {0x7f000001, static_cast<std::uint16_t>(36000 + getpid() % 4000)};
    o.duration_s = 3.0;
    o.key_path = key_path;
    o.sim.imu_clock.timing = timing;
    o.sim.imu_clock.data_ready_lost_s = lost_s;
    std::atomic<bool> stop{false};
    return run_realtime(load_vehicle(preset_path("micro_s3_cam")), o, stop);
  };
  const RealtimeSummary timer = run(ImuTiming::kTimer, -1.0);
  const RealtimeSummary ready = run(ImuTiming::kDataReady, -1.0);
  const RealtimeSummary lost = run(ImuTiming::kDataReady, 1.5);
  for (const RealtimeSummary* s : {&timer, &ready, &lost})
    ASSERT_TRUE(s->error.empty()) << s->error;
  ASSERT_TRUE(timer.sample_age_known && ready.sample_age_known);
  EXPECT_GT(timer.sample_age_p50_us, 800u);  // half a 2.5 ms period, give or take the beat
  EXPECT_LT(ready.sample_age_p50_us * 4, timer.sample_age_p50_us);
  EXPECT_EQ(ready.wake, WakeSource::kDataReady);
  EXPECT_NEAR(ready.achieved_rate_hz, 399.2, 8.0);
  EXPECT_EQ(lost.wake, WakeSource::kTimer);
  EXPECT_NEAR(lost.achieved_rate_hz, 399.2, 12.0);  // a few periods lost to the missed waits
  std::filesystem::remove_all(std::filesystem::path(key_path).parent_path());
}

// Replay after a reboot: signed commands captured on the way to one run of the simulated drone
// are replayed to the next run (a new boot session). Every one is refused and counted, and none
// arms the drone.
TEST(Realtime, CommandsCapturedBeforeARestartAreRefusedAfterIt) {
  ports::LinkKey key{};
  const std::string key_path = fresh_key("swiftlet_reboot", key);
  const Vehicle v = load_vehicle(preset_path("micro_s3_cam"));
  RealtimeOptions o;
  o.bind = {0x7f000001, static_cast<std::uint16_t>(46000 + getpid() % 10000)};
  o.duration_s = 10.0;
  o.key_path = key_path;
  o.camera = false;
  const ports::HmacAuthenticator mac(key);
  std::vector<std::vector<std::uint8_t>> captured;
  {
    std::atomic<bool> ready{false}, stop{false};
    o.ready = &ready;
    RealtimeSummary first;
    std::thread drone([&] { first = run_realtime(v, o, stop); });
    while (!ready.load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    Relay relay(o.bind);
    ports::PosixUdp udp;
    ASSERT_TRUE(udp.open({0x7f000001, 0}));
    ground::GroundLink client(udp, mac, relay.socket.local(), ports::host_counter_start());
    ASSERT_TRUE(connect(client, udp));
    link::CommandMessage c;
    for (int i = 0; i < 100; ++i) {  // arm switch off, then on: these commands armed it
      c.arm = i >= 60;
      client.send_command(c, ports::monotonic_ns() / 1000);
      client.poll(ports::monotonic_ns() / 1000);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    stop.store(true);
    drone.join();
    ASSERT_TRUE(first.error.empty()) << first.error;
    EXPECT_GE(first.link.received, 90u);
    const std::lock_guard<std::mutex> lock(relay.recorded_mutex);
    for (const auto& d : relay.recorded) {
      link::Header h;
      if (link::parse_header(d.data(), d.size(), h) == link::LinkError::kOk &&
          h.type == link::MessageType::kCommand) {
        captured.push_back(d);
      }
    }
  }
  ASSERT_GE(captured.size(), 90u);

  std::atomic<bool> ready{false}, stop{false};
  std::atomic<int> state{0};
  o.ready = &ready;
  o.observe = [&](const Simulation& s) {
    state.store(std::max(state.load(), static_cast<int>(s.controller().state())));
  };
  RealtimeSummary second;
  std::thread drone([&] { second = run_realtime(v, o, stop); });
  while (!ready.load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ports::PosixUdp attacker;
  ASSERT_TRUE(attacker.open({0x7f000001, 0}));
  for (const auto& d : captured) {
    attacker.send(o.bind, d.data(), d.size());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // at the rate they were sent
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  stop.store(true);
  drone.join();
  ASSERT_TRUE(second.error.empty()) << second.error;
  EXPECT_EQ(second.link.received, 0u);
  EXPECT_EQ(second.link.by_reason[static_cast<std::size_t>(link::LinkError::kWrongSession)],
            captured.size());
  EXPECT_EQ(second.link.rejected, captured.size());
  EXPECT_EQ(state.load(),
            static_cast<int>(FlightState::kDisarmed));  // never armed, not for one tick
  std::filesystem::remove_all(std::filesystem::path(key_path).parent_path());
}

}  // namespace
}  // namespace swiftlet::sim
