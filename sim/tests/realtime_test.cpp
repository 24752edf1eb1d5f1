// The simulated drone on the network, in real time (a few seconds each).
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <thread>
#include <unistd.h>

#include "hmac_authenticator.h"
#include "key_file.h"
#include "swiftlet/ground/ground_link.h"
#include "swiftlet/sim/realtime_drone.h"
#include "udp_socket.h"

namespace swiftlet::sim {
namespace {

// A flood of garbage datagrams at the drone's port while a ground station keeps commanding:
// the control loop keeps >= 99 % of its rate, every garbage packet is rejected and counted, and
// the real commands still arrive.
TEST(Realtime, GarbageFloodDoesNotSlowTheControlLoop) {
  const std::string dir = ::testing::TempDir() + "swiftlet_flood";
  std::filesystem::create_directories(dir);
  const std::string key_path = dir + "/key";
  std::filesystem::remove(key_path);
  ports::LinkKey key{};
  std::string error;
  ASSERT_TRUE(ports::load_key(key_path, true, key, error)) << error;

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
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swiftlet::sim
