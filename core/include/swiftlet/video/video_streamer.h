// The drone's video sender (comms core): takes frames from the camera into the FIFO, and sends
// the oldest waiting one as VideoChunk datagrams, a bounded number per poll so the comms loop
// keeps serving commands and telemetry between them. Unsigned: see docs/protocol.md.
#pragma once

#include <cstddef>
#include <cstdint>

#include "swiftlet/hal/camera.h"
#include "swiftlet/hal/udp.h"
#include "swiftlet/link/framing.h"
#include "swiftlet/video/camera_rate.h"
#include "swiftlet/video/chunker.h"
#include "swiftlet/video/frame_fifo.h"

namespace swiftlet::video {

inline constexpr std::uint16_t kDefaultVideoPort = 14651;

struct VideoStreamerSettings {
  ChunkerSettings chunker;
  hal::Endpoint destination;  // no port: frames are taken and released, nothing is sent
  std::uint16_t chunks_per_poll = 32;
};

struct VideoStreamerStats {
  std::uint32_t frames_captured = 0;
  std::uint32_t frames_sent = 0;
  std::uint32_t frames_dropped = 0;   // overwritten in the FIFO before they were sent
  std::uint32_t frames_rejected = 0;  // the chunker refused them (too large)
  std::uint32_t chunks_sent = 0;
  std::uint32_t send_failures = 0;  // the network stack refused a datagram
};

class VideoStreamer {
 public:
  static constexpr std::size_t kFifoCapacity = 2;

  VideoStreamer(hal::Camera& camera, hal::Udp& udp, const VideoStreamerSettings& settings);

  void set_destination(const hal::Endpoint& to) { settings_.destination = to; }
  void poll(std::uint32_t now_us);

  const VideoStreamerStats& stats() const { return stats_; }
  // True when the camera's rate has just fallen below (or come back to) what it should
  // deliver, with the words for the ground in `text` (CameraRateMonitor).
  bool take_rate_notice(char (&text)[link::kMaxStatusText + 1]);
  const CameraRateMonitor& camera_rate() const { return rate_; }
  const ChunkerStats& chunker_stats() const { return chunker_.stats(); }
  std::size_t waiting() const { return fifo_.size(); }

 private:
  void finish_current();

  hal::Camera& camera_;
  hal::Udp& udp_;
  VideoStreamerSettings settings_;
  VideoStreamerStats stats_;
  FrameFifo<kFifoCapacity> fifo_;
  CameraRateMonitor rate_;
  bool rate_notice_ = false;
  char rate_text_[link::kMaxStatusText + 1] = {};
  VideoChunker chunker_;
  hal::CameraFrame current_;
  bool sending_ = false;
  std::uint32_t next_frame_id_ = 1;
  std::uint32_t sequence_ = 0;
  std::uint8_t payload_[link::kMaxPacket];
  std::uint8_t packet_[link::kMaxPacket];
};

}  // namespace swiftlet::video
