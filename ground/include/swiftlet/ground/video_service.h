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

#include "swiftlet/ground/video_receiver.h"
#include "udp_socket.h"

namespace swiftlet::ground {

struct VideoServiceSettings {
  int quality = 80;        // of the MJPEG re-encode
  int wait_ms = 2;         // longest wait for a datagram before polling the reassembler
};

// What the telemetry reports of the video (copied out under a lock, a few times a second).
struct VideoSummary {
  VideoStats stats;
  DecoderStats decoder;
  std::uint64_t latency_p50_us = 0;
  std::uint32_t frames_encoded = 0;  // re-encoded for viewers
};

class VideoService {
 public:
  using FrameSink = std::function<void(std::shared_ptr<const std::vector<std::uint8_t>>)>;
  // Starts the thread. `socket` must be open and outlive the service; `sink` is called on the
  // video thread with each re-encoded frame (hand it to the HTTP server's thread from there).
  VideoService(ports::PosixUdp& socket, VideoReceiverSettings receiver, VideoServiceSettings settings, FrameSink sink);
  ~VideoService();  // stops and joins the thread
  VideoService(const VideoService&) = delete;
  VideoService& operator=(const VideoService&) = delete;

  void set_viewers(std::size_t n) { viewers_.store(n, std::memory_order_relaxed); }
  VideoSummary summary() const;

 private:
  void run();

  ports::PosixUdp& socket_;
  VideoReceiver receiver_;
  VideoServiceSettings settings_;
  FrameSink sink_;
  std::atomic<std::size_t> viewers_{0};
  std::atomic<bool> stop_{false};
  mutable std::mutex summary_mutex_;
  VideoSummary summary_;
  std::thread thread_;  // last: started when everything above is ready
};

}  // namespace swiftlet::ground
