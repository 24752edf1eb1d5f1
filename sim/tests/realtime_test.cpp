// The simulated drone on the network, in real time (a few seconds each).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <thread>
#include <unistd.h>

#include "hmac_authenticator.h"
#include "key_file.h"
#include "swiftlet/ground/ground_link.h"
#include "swiftlet/sim/realtime_drone.h"
#include "swiftlet/math/angle.h"
#include "swiftlet/sim/random.h"
#include "udp_socket.h"

namespace swiftlet::sim {
namespace {

// A fresh link key in its own temporary directory; returns the key file's path.
std::string fresh_key(const std::string& name, ports::LinkKey& key) {
  const std::string dir = ::testing::TempDir() + name;
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/key";
  std::filesystem::remove(path);
  std::string error;
  EXPECT_TRUE(ports::load_key(path, true, key, error)) << error;
  return path;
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
      for (std::uint8_t& b : junk) b = static_cast<std::uint8_t>((x = x * 1664525u + 1013904223u) >> 24);
      junk[0] = 'S';
      junk[1] = 'W';  // half of them get past the magic check
      if (udp.send(o.bind, junk, 16 + (x % 200))) garbage_sent.fetch_add(1);
    }
  });
  ports::PosixUdp udp;
  ASSERT_TRUE(udp.open({0x7f000001, 0}));
  const ports::HmacAuthenticator mac(key);
  ground::GroundLink client(udp, mac, o.bind, ports::host_counter_start());
  for (int i = 0; i < 150; ++i) {  // 3 s of commands at 50 Hz
    client.send_command(link::CommandMessage{}, monotonic_ns() / 1000);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    client.poll();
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
    o.bind = {0x7f000001, static_cast<std::uint16_t>(41000 + static_cast<std::uint64_t>(getpid() % 10000) + seed)};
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

    Random rng(seed, 7);
    const double cut_after = 4.0 + 3.0 * static_cast<double>(rng.uniform());  // s of flight
    link::CommandMessage c;
    const std::uint64_t start = monotonic_ns();
    auto seconds = [&] { return static_cast<double>(monotonic_ns() - start) * 1e-9; };
    while (seconds() < 1.6 + cut_after) {  // arm switch off 1.2 s, on with throttle down, fly
      const double t = seconds();
      c.arm = t > 1.2;
      c.throttle = t < 1.5 ? 0.0f
                           : std::clamp(hover_stick + 0.3f * (z.load() + 1.5f) + 0.2f * vz.load(), 0.0f, 1.0f);
      client.send_command(c, monotonic_ns() / 1000);
      client.poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ASSERT_EQ(state.load(), static_cast<int>(FlightState::kArmed)) << "seed " << seed;
    ASSERT_FALSE(on_ground.load()) << "seed " << seed;
    relay.cut.store(true);
    const double cut_at = seconds();
    double failsafe_at = -1.0;
    float worst_tilt = 0.0f;
    while (seconds() < cut_at + 30.0 && state.load() != static_cast<int>(FlightState::kDisarmed)) {
      if (failsafe_at < 0 && state.load() == static_cast<int>(FlightState::kFailsafe)) failsafe_at = seconds();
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

}  // namespace
}  // namespace swiftlet::sim
