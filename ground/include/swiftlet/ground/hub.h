// Hub: the one owner of the drone link on the ground, serving every front-end -- the web page
// (GroundStation), ROS, MAVLink, a script -- through one in-process interface. A front-end is a
// thin adapter: it registers a HubListener to be told of each telemetry snapshot, status text,
// parameter value and shown video frame, opens a pilot *source* to send sticks, arm and kill,
// and asks for parameters. It never touches the link; adding one changes nothing here.
//
// One pilot authority for every source (PilotGate, docs/ground-station.md "Who flies"): the
// source that sends input with its deadman held while the pilot's is not becomes the pilot;
// every other source's sticks are refused (kNotPilot, the front-end tells its user why, naming
// the pilot's kind); kill is taken from any source; a source that stops sending is not flown
// (its input goes stale), so the drone's own failsafe acts. Commands leave at 50 Hz.
//
// Runs on one thread (the ground station's event loop): every call, and every listener call,
// happens there. Front-ends with threads of their own (roscpp's) post their calls to it.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "swiftlet/ground/ground_link.h"
#include "swiftlet/ground/latency_window.h"
#include "swiftlet/ground/mjpeg_frame.h"
#include "swiftlet/ground/pilot_gate.h"
#include "swiftlet/ground/video_service.h"

namespace swiftlet::ground {

using SourceId = ClientId;

// What kind of program a pilot source is: said to the others when it holds the controls.
enum class SourceKind : std::uint8_t { kPage, kRos, kMavlink, kScript };
const char* to_string(SourceKind k);

class HubListener {
 public:
  virtual void on_telemetry(const ReceivedTelemetry&) {}
  virtual void on_status_text(const link::StatusTextMessage&) {}
  // Every parameter value the drone sends (answers to any source's requests: match by name).
  virtual void on_param_value(const link::ParamValueMessage&) {}
  // A frame the video receiver showed, re-encoded (only while some listener wants_frames()).
  virtual void on_frame(const std::shared_ptr<const MjpegFrame>&) {}
  virtual bool wants_frames() const { return false; }

 protected:
  ~HubListener() = default;
};

struct HubSettings {
  std::uint64_t command_period_us = 20'000;     // 50 Hz to the drone
  std::uint64_t heartbeat_period_us = 200'000;  // so the drone keeps sending its telemetry here
  PilotGateSettings gate;
};

struct HubStats {
  std::uint64_t commands_sent = 0;
  std::uint64_t snapshots = 0;              // telemetry snapshots handed to the listeners
  std::uint64_t frames = 0;                 // shown frames handed to the listeners
  std::uint64_t refused_not_connected = 0;  // parameter requests before the drone answered
  double link_rx_hz = 0.0;                  // the drone's telemetry packets per second, last second
  // From a pilot input arriving to the first command carrying it leaving for the drone (the
  // 50 Hz grid's wait), over the last 512 inputs flown.
  std::uint64_t input_to_command_p50_us = 0, input_to_command_p99_us = 0;
};

class Hub {
 public:
  using Clock = std::function<std::uint64_t()>;  // monotonic microseconds
  Hub(GroundLink& link, Clock clock, HubSettings s = {});
  Hub(const Hub&) = delete;
  Hub& operator=(const Hub&) = delete;

  void add_listener(HubListener* l);
  void remove_listener(HubListener* l);

  // Pilot sources. close_source() of the pilot ends its authority at once.
  SourceId open_source(SourceKind kind);
  void close_source(SourceId id);
  InputResult pilot_input(SourceId id, const PilotInput& in);
  void kill(SourceId id);
  SourceId pilot() const { return gate_.pilot(); }
  bool pilot_live() const { return gate_.live(clock_()); }
  // The pilot's kind (for "ROS is flying"); kPage when there is none.
  SourceKind kind_of(SourceId id) const;

  // Parameter requests; false (nothing sent) until the drone has answered (no session yet).
  bool connected_to_drone() const { return link_.has_session(); }
  bool list_params();
  bool get_param(const std::string& name);
  bool set_param(const std::string& name, float value);

  // A frame shown by the video receiver (from the video thread, posted here).
  void publish_frame(std::shared_ptr<const MjpegFrame> frame);
  bool frames_wanted() const;
  // The video's figures, for front-ends that report them (set by the runtime each tick).
  void set_video(const VideoSummary& v) {
    video_ = v;
    has_video_ = true;
  }
  const VideoSummary* video() const { return has_video_ ? &video_ : nullptr; }

  // Heartbeats, the link, replies and texts, commands on the 50 Hz grid, then every new
  // telemetry snapshot to the listeners. Call every few ms.
  void tick();

  const GroundLink& link() const { return link_; }
  const PilotGate& gate() const { return gate_; }
  const HubStats& stats() const { return stats_; }
  std::uint64_t now() const { return clock_(); }

 private:
  template <typename F>
  void each_listener(F&& f);
  bool connected();  // the drone's session is known; counts a refusal otherwise

  GroundLink& link_;
  Clock clock_;
  HubSettings s_;
  PilotGate gate_;
  HubStats stats_;
  std::vector<HubListener*> listeners_;
  std::map<SourceId, SourceKind> sources_;
  SourceId next_source_ = 1;
  std::uint64_t next_command_us_ = 0, next_heartbeat_us_ = 0;
  std::uint64_t last_input_flown_us_ = 0;
  LatencyWindow input_to_command_{512};
  std::uint64_t rate_window_start_us_ = 0;
  std::uint32_t rate_window_packets_ = 0;
  VideoSummary video_;
  bool has_video_ = false;
};

}  // namespace swiftlet::ground
