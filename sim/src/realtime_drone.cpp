#include "swiftlet/sim/realtime_drone.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <thread>

#include "hmac_authenticator.h"
#include "host_thread.h"
#include "key_file.h"
#include "monotonic_clock.h"
#include "swiftlet/runtime/comms_task.h"
#include "swiftlet/sim/jitter_histogram.h"
#include "swiftlet/sim/sim_board.h"
#include "udp_socket.h"

namespace swiftlet::sim {

using ports::make_realtime;
using ports::monotonic_ns;
using ports::pin_to_cpu;
using ports::sleep_until_ns;

namespace {

// Sleeps to `spin_ns` before the deadline, then spins: the kernel's wake-up latency on a shared
// host is hundreds of microseconds at p99, a spin on the dedicated control CPU is not. (On the
// S3 the control task is woken by a hardware timer instead.)
void wait_until_ns(std::uint64_t deadline, std::uint64_t spin_ns) {
  if (deadline > spin_ns) sleep_until_ns(deadline - spin_ns);
  while (monotonic_ns() < deadline) {
  }
}

}  // namespace

RealtimeSummary run_realtime(const Vehicle& v, const RealtimeOptions& o, std::atomic<bool>& stop) {
  RealtimeSummary summary;
  ports::LinkKey key{};
  if (!ports::load_key(o.key_path, true, key, summary.error)) return summary;
  ports::PosixUdp udp;
  if (!udp.open(o.bind)) {
    summary.error = udp.error();
    return summary;
  }
  const ports::HmacAuthenticator mac(key);
  if (o.ready != nullptr) o.ready->store(true);

  Simulation sim(v, o.sim);
  sim.set_link(false);  // commands come from the network now
  const std::uint64_t t0 = monotonic_ns();
  // The flight core's clock: microseconds since start, offset so that 0 never occurs.
  auto now_us = [t0] { return 1'000'000ull + (monotonic_ns() - t0) / 1000ull; };
  sim.set_time_source(now_us);

  link::ParamRequestQueue requests;
  link::ParamReplyQueue replies;
  link::DroneLinkSettings ls;
  ls.telemetry_hz = o.telemetry_hz;
  ls.ground = o.ground;
  ls.counter_start = ports::host_counter_start();
  ls.session = ports::random_link_id();  // a new boot: replays of the last run's commands fail
  link::DroneLink drone_link(udp, mac, sim.command_input(), sim.telemetry_output(), requests,
                             replies, ls);
  ParameterService parameter_service(sim.parameter_channel(), requests, replies);

  const std::uint64_t period_ns =
      static_cast<std::uint64_t>(1e9 / static_cast<double>(sim.control_rate_hz()));
  const std::uint64_t end_ns =
      o.duration_s > 0.0 ? t0 + static_cast<std::uint64_t>(o.duration_s * 1e9) : ~0ull;
  JitterHistogram jitter;
  JitterHistogram sample_age;  // ImuTiming other than kAtTick
  // The series per tick only on request, for a bounded run (the link bench).
  std::vector<std::uint32_t> series;
  const std::size_t series_cap =
      o.keep_jitter_series && o.duration_s > 0.0
          ? static_cast<std::size_t>(o.duration_s * sim.control_rate_hz()) + 16
          : 0;
  series.reserve(series_cap);
  // The model belongs to the control thread; the comms side's battery pin and height sensor
  // read it through the board's triple buffer.
  SimBoard board(o.log);
  auto publish_board = [&sim, &board] {
    board.publish({sim.model().battery_voltage(), -sim.model().state().position.z});  // NED: z down
  };
  publish_board();  // before the threads start: the first telemetry has it
  std::uint64_t last_tick = 0;
  std::vector<std::uint8_t> load(1000, 0x55);
  double load_credit = 0.0;

  SimCamera camera(o.camera_settings);
  video::VideoStreamerSettings vs;
  vs.chunker = o.chunker;
  vs.destination = o.video_to;
  video::VideoStreamer streamer(camera, udp, vs);
  if (o.camera) camera.start([&] { return static_cast<std::uint32_t>(now_us()); });

  // The drone's own comms task body, on the simulator's board.
  ConsoleQueue console;
  CommsTaskSettings cs;
  cs.battery.divider = 1.0f;  // SimBoard::read_mv
  cs.camera_name = o.camera ? "simulated" : "none";
  cs.video_to = o.video_to;
  CommsTask comms(CommsTaskPorts{drone_link, parameter_service, o.camera ? &streamer : nullptr,
                                 &board, &board, board, board, board, console},
                  cs);

  auto comms_step = [&] {
    comms.step(now_us());
    if (o.comms_load_bytes_per_s > 0.0 && drone_link.video_destination().valid()) {
      load_credit += o.comms_load_bytes_per_s * 1e-3;  // called about every millisecond
      while (load_credit >= static_cast<double>(load.size())) {
        udp.send(drone_link.video_destination(), load.data(), load.size());  // like video chunks
        load_credit -= static_cast<double>(load.size());
      }
    }
  };
  auto control_step = [&](std::uint64_t deadline) {
    const std::uint64_t start = monotonic_ns();
    if (last_tick != 0) {
      const std::uint64_t period = start - last_tick;
      const std::uint64_t dev = period > period_ns ? period - period_ns : period_ns - period;
      const auto us = static_cast<std::uint32_t>(std::min<std::uint64_t>(dev / 1000, 0xFFFFFFFFu));
      jitter.add(us);
      if (series.size() < series_cap) series.push_back(us);
    }
    last_tick = start;
    sim.tick();
    if (o.sim.imu_clock.timing != ImuTiming::kAtTick) sample_age.add(sim.last_sample_age_us());
    publish_board();
    if (o.camera)
      camera.pose_input().write({sim.model().state().position, sim.model().state().attitude});
    if (o.on_tick) o.on_tick(sim.controller().telemetry().command_sequence, monotonic_ns());
    if (o.observe) o.observe(sim);
    if (monotonic_ns() > deadline + period_ns) ++summary.overruns;
  };
  // The next tick's deadline; after falling more than a period behind, resync to now.
  auto next_deadline = [&](std::uint64_t deadline) {
    const std::uint64_t now = monotonic_ns();
    return now > deadline + 2 * period_ns ? now + period_ns : deadline + period_ns;
  };
  // One wake-up of the control thread, as the S3's control task: on the timer, the next
  // deadline; woken by the IMU's data-ready, its next sample instant plus the wake latency. A
  // data-ready that does not come is a wait that times out, reported to the supervisor, which
  // moves the loop to the timer (then the timer starts from now).
  auto to_ns = [t0](std::uint64_t us) { return t0 + (us - 1'000'000ull) * 1000ull; };
  const auto latency_ns = static_cast<std::uint64_t>(o.sim.imu_clock.wake_latency_us * 1e3);
  auto wake_and_step = [&](std::uint64_t& deadline) {
    if (sim.wake_source() != WakeSource::kDataReady) {
      wait_until_ns(deadline, o.spin_us * 1000ull);
      control_step(deadline);
      deadline = next_deadline(deadline);
      return;
    }
    const std::uint64_t now = now_us();
    if (!sim.data_ready_present(now)) {
      sleep_until_ns(to_ns(now + sim.wait_timeout_us()));
      if (sim.on_wait(false)) deadline = monotonic_ns() + period_ns;
      return;
    }
    deadline = to_ns(sim.imu_instant_after(now)) + latency_ns;
    wait_until_ns(deadline, o.spin_us * 1000ull);
    sim.on_wait(true);
    control_step(deadline);
  };

  if (o.dual_threads) {
    std::atomic<bool> done{false};
    std::thread control([&] {
      pin_to_cpu(1);
      make_realtime(80);
      std::uint64_t deadline = monotonic_ns() + period_ns;
      while (!stop.load() && deadline < end_ns) wake_and_step(deadline);
      done.store(true);
    });
    pin_to_cpu(0);
    while (!done.load()) {
      comms_step();
      udp.wait_readable(1);  // wakes on a datagram or after 1 ms
    }
    control.join();
  } else {
    make_realtime(80);
    std::uint64_t deadline = monotonic_ns() + period_ns;
    while (!stop.load() && deadline < end_ns) {
      wake_and_step(deadline);
      comms_step();
    }
  }

  summary.ticks = sim.ticks();
  summary.seconds = static_cast<double>(monotonic_ns() - t0) * 1e-9;
  summary.achieved_rate_hz =
      summary.seconds > 0 ? static_cast<double>(summary.ticks) / summary.seconds : 0.0;
  summary.jitter_p50_us = jitter.percentile(0.50);
  summary.jitter_p99_us = jitter.percentile(0.99);
  summary.jitter_max_us = jitter.max();
  summary.sample_age_known = sample_age.count() > 0;
  summary.sample_age_p50_us = sample_age.percentile(0.50);
  summary.sample_age_p99_us = sample_age.percentile(0.99);
  summary.wake = sim.wake_source();
  summary.link = drone_link.stats();
  camera.stop();
  summary.video = streamer.stats();
  summary.camera = camera.stats();
  summary.jitter_series = std::move(series);
  return summary;
}

}  // namespace swiftlet::sim
