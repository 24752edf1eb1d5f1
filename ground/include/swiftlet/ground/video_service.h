// The ground station's video on a thread of its own: datagrams from the video port into the
// VideoReceiver (reassembly, decoding, concealment), and each frame shown re-encoded as JPEG for
// the MJPEG viewers, only while one is watching. The command and telemetry loop never waits
// for any of it, so video, forged or real, can slow the video but never the link to the drone.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "swiftlet/ground/drone_clock.h"
#include "swiftlet/ground/latency_window.h"
#include "swiftlet/ground/mjpeg_frame.h"
#include "swiftlet/ground/video_receiver.h"
#include "udp_socket.h"

namespace swiftlet::ground {

struct VideoServiceSettings {
  int quality = 80;  // of the MJPEG re-encode
  int wait_ms = 2;   // longest wait for a datagram before polling the reassembler
};

// What the telemetry reports of the video (copied out under a lock, a few times a second).
struct VideoSummary {
  VideoStats stats;
  DecoderStats decoder;
  std::uint64_t latency_p50_us = 0;          // first chunk to shown (the receiver's own time)
  std::uint64_t capture_latency_p50_us = 0;  // camera to shown, 0 until the drone's clock is known
  // frames the drone sent per second of its camera's clock (ids / capture times)
  double sent_fps = 0.0;
  std::uint32_t frames_encoded = 0;  // re-encoded for viewers (concealed ones)
  std::uint32_t frames_passed = 0;   // handed to viewers as the drone sent them (whole ones)
};

class VideoService {
 public:
  using FrameSink = std::function<void(std::shared_ptr<const MjpegFrame>)>;
  // Starts the thread. `socket` must be open and outlive the service; `sink` is called on the
  // video thread with each re-encoded frame (hand it to the HTTP server's thread from there).
  VideoService(ports::PosixUdp& socket, VideoReceiverSettings receiver,
               VideoServiceSettings settings, FrameSink sink);
  ~VideoService();  // stops and joins the thread
  VideoService(const VideoService&) = delete;
  VideoService& operator=(const VideoService&) = delete;

  void set_viewers(std::size_t n) { viewers_.store(n, std::memory_order_relaxed); }
  // The drone's clock as the link knows it (GroundLink::drone_clock()), so that frames' capture
  // times map to this station's clock. Call every so often (the drift is tens of ppm).
  void set_drone_clock(const DroneClock& clock);
  VideoSummary summary() const;

 private:
  void run();
  void on_shown(const ShownFrame& f);

  ports::PosixUdp& socket_;
  VideoReceiver receiver_;
  VideoServiceSettings settings_;
  FrameSink sink_;
  std::atomic<std::size_t> viewers_{0};
  std::atomic<bool> stop_{false};
  mutable std::mutex summary_mutex_;  // summary_ and clock_
  VideoSummary summary_;
  DroneClock clock_;
  // The video thread's own: camera-to-shown latencies (a ring) and the sent-rate window.
  LatencyWindow capture_latencies_{256};
  std::uint32_t rate_first_id_ = 0, rate_first_capture_us_ = 0;
  bool rate_started_ = false;
  std::thread thread_;  // last: started when everything above is ready
};

}  // namespace swiftlet::ground
