// RealtimeDrone: the simulated drone on the network, behaving as the ESP32-S3 will: it listens
// for the link on UDP (14650 by default), flies the simulation in real time with the control
// loop at ctl.rate_hz, and sends telemetry back.
//
// The two threads run the drone's own task bodies (runtime/control_task.h inside Simulation::tick,
// runtime/comms_task.h on SimBoard), so what flies here is what flies on the S3.
//
// Dual threads (default, the seed paper's dual-core split): the control thread, pinned to CPU 1,
// sleeps to absolute deadlines (clock_nanosleep TIMER_ABSTIME) and runs one control step per
// period; the comms thread, on CPU 0, runs the comms step about every millisecond. Single
// thread: one loop does both, as the paper's single-core baseline. They share only the
// wait-free buffers.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "swiftlet/hal/comms_hal.h"
#include "swiftlet/hal/udp.h"
#include "swiftlet/link/drone_link.h"
#include "swiftlet/sim/sim_camera.h"
#include "swiftlet/sim/simulation.h"
#include "swiftlet/video/video_streamer.h"

namespace swiftlet::sim {

struct RealtimeOptions {
  hal::Endpoint bind{0x7f000001, 14650};
  hal::Endpoint
      ground;  // fixed ground station for telemetry; invalid: the last authenticated sender
  bool dual_threads = true;
  float telemetry_hz = 50.0f;
  double duration_s = 0.0;  // 0: until stopped
  std::string key_path;     // empty: the default key file (created if absent)
  SimConfig sim;
  // A synthetic video-like load on the comms side (bytes per second sent to the peer), for the
  // loop-jitter experiment: 25 FPS x 20 KB = 500 000.
  double comms_load_bytes_per_s = 0.0;
  // The camera: rendered, encoded and streamed as VideoChunks (docs/video.md). The video goes
  // to `video_to`, or, without a port there, to the link's ground station at its video port.
  bool camera = false;
  SimCameraSettings camera_settings;
  video::ChunkerSettings chunker;
  hal::Endpoint video_to;
  // sleep until this long before each deadline, then spin (0: sleep only)
  std::uint32_t spin_us = 500;
  // fill RealtimeSummary::jitter_series (one value per tick; needs duration_s)
  bool keep_jitter_series = false;
  // Called on the control thread after every tick with the sequence number of the command the
  // tick flew and the monotonic time (ns): for measuring command-to-motor latency.
  std::function<void(std::uint32_t, std::uint64_t)> on_tick;
  // Called on the control thread after every tick with the simulation (tests read the truth).
  std::function<void(const Simulation&)> observe;
  std::atomic<bool>* ready = nullptr;  // set true once the socket is bound
  // The drone's log lines (SimBoard); empty: stderr.
  std::function<void(hal::LogLevel, const char*)> log;
};

struct RealtimeSummary {
  std::uint64_t ticks = 0;
  double seconds = 0.0;
  double achieved_rate_hz = 0.0;
  std::uint32_t jitter_p50_us = 0, jitter_p99_us = 0, jitter_max_us = 0;  // whole run
  std::uint32_t overruns = 0;
  // How old each tick's IMU sample was (SimConfig::imu_clock other than kAtTick), whole run.
  bool sample_age_known = false;
  std::uint32_t sample_age_p50_us = 0, sample_age_p99_us = 0;
  WakeSource wake = WakeSource::kTimer;  // at the end (data-ready lost: the timer)
  link::DroneLinkStats link;
  video::VideoStreamerStats video;
  SimCameraStats camera;
  std::vector<std::uint32_t> jitter_series;  // us, when keep_jitter_series
  std::string error;                         // non-empty: it could not start
};

// Runs until `stop` becomes true or the duration elapses.
RealtimeSummary run_realtime(const Vehicle& v, const RealtimeOptions& options,
                             std::atomic<bool>& stop);

}  // namespace swiftlet::sim
