// GroundStation: the ground station's logic between its browser pages and the drone, on the
// HTTP server's event loop. Page messages (page_messages.h) go to the PilotGate (sticks, arm,
// kill) or to the link as parameter requests; the drone's telemetry, parameter values and status
// texts go to every page. Commands leave at a fixed 50 Hz, and only while the gate allows:
// close the page, release the deadman or let the page freeze, and the drone's failsafe acts.
//
// Messages down (JSON, "t" says which; docs/ground-station.md has the fields):
//   hello      {client}                      on opening: the page's own id
//   telemetry  telemetry_json.h's fields + video, pilot {client, live}, gcs counters; every
//              snapshot (a page that was still reading gets a JSON array of them)
//   param      {index, count, name, value, type, result, min, max, unit, description}
//   status     {severity, text}              the drone's status texts, and kills
//   error      {why}                         a message of this page that was refused
//   clock      {page_ms, gcs_us}             the answer to the page's clock message (its time and
//                                            the station's steady clock, for the video's latency)
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "swiftlet/ground/ground_link.h"
#include "swiftlet/ground/http_server.h"
#include "swiftlet/ground/pilot_gate.h"
#include "swiftlet/ground/video_service.h"

namespace swiftlet::ground {

struct GroundStationSettings {
  std::uint64_t command_period_us = 20'000;    // 50 Hz to the drone
  std::uint64_t heartbeat_period_us = 200'000; // so the drone sends its telemetry here
  PilotGateSettings gate;
};

struct GroundStationStats {
  std::uint64_t page_messages = 0;
  std::uint64_t page_refused = 0;   // malformed or out-of-range messages (answered with an error)
  std::uint64_t commands_sent = 0;
  std::uint64_t telemetry_published = 0;
  double link_rx_hz = 0.0;          // the drone's telemetry packets per second, last second
};

class GroundStation {
 public:
  using Clock = std::function<std::uint64_t()>;  // monotonic microseconds
  // Installs itself as the server's WebSocket handlers; both must outlive it.
  GroundStation(GroundLink& link, HttpServer& server, Clock clock, GroundStationSettings s = {});
  ~GroundStation();
  GroundStation(const GroundStation&) = delete;
  GroundStation& operator=(const GroundStation&) = delete;

  // Runs the link: heartbeats, commands, replies to the pages, telemetry. Call every few ms.
  // `video` (optional) adds the video statistics to the telemetry.
  void tick(const VideoSummary* video = nullptr);

  const PilotGate& gate() const { return gate_; }
  const GroundStationStats& stats() const { return stats_; }

 private:
  void on_message(WebClientId client, std::string_view text);
  void refuse(WebClientId client, const std::string& why);
  void forward_replies();
  void publish_telemetry(std::uint64_t now, const VideoSummary* video);
  nlohmann::json snapshot_json(const ReceivedTelemetry& r, std::uint64_t now, const VideoSummary* video) const;

  GroundLink& link_;
  HttpServer& server_;
  Clock clock_;
  GroundStationSettings s_;
  PilotGate gate_;
  GroundStationStats stats_;
  std::uint64_t next_command_us_ = 0, next_heartbeat_us_ = 0;
  std::uint64_t rate_window_start_us_ = 0;
  std::uint32_t rate_window_packets_ = 0;
};

}  // namespace swiftlet::ground
