// GroundStation: the web page's front-end on the Hub (hub.h), on the HTTP server's event loop.
// Each page's WebSocket is a pilot source of the hub; its messages (page_messages.h) become
// pilot input, kills and parameter requests; the hub's telemetry snapshots, parameter values,
// status texts and shown frames go to every page (frames to the MJPEG viewers).
//
// Messages down (JSON, "t" says which; docs/ground-station.md has the fields):
//   hello      {client, log_header}          on opening: the page's own id (its hub source)
//   telemetry  telemetry_json.h's fields + video, pilot {client, live, kind}, gcs counters; every
//              snapshot (a page that was still reading gets a JSON array of them)
//   param      {index, count, name, value, type, result, min, max, unit, description}
//   status     {severity, text}              the drone's status texts, and kills
//   error      {why}                         a message of this page that was refused
//   clock      {page_ms, gcs_us}             the answer to the page's clock message (its time and
//                                            the station's steady clock, for the video's latency)
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "swiftlet/ground/http_server.h"
#include "swiftlet/ground/hub.h"

namespace swiftlet::ground {

struct GroundStationStats {
  std::uint64_t page_messages = 0;
  std::uint64_t page_refused = 0;  // malformed or out-of-range messages (answered with an error)
  std::uint64_t telemetry_published = 0;
};

class GroundStation final : public HubListener {
 public:
  // Installs itself as the server's WebSocket handlers and as a listener of the hub; both must
  // outlive it.
  GroundStation(Hub& hub, HttpServer& server);
  ~GroundStation();
  GroundStation(const GroundStation&) = delete;
  GroundStation& operator=(const GroundStation&) = delete;

  const GroundStationStats& stats() const { return stats_; }

  void on_telemetry(const ReceivedTelemetry& r) override;
  void on_status_text(const link::StatusTextMessage& m) override;
  void on_param_value(const link::ParamValueMessage& v) override;
  void on_frame(const std::shared_ptr<const MjpegFrame>& frame) override;
  bool wants_frames() const override;

 private:
  void on_message(WebClientId client, std::string_view text);
  void refuse(WebClientId client, const std::string& why);
  SourceId source_of(WebClientId client) const;
  nlohmann::json snapshot_json(const ReceivedTelemetry& r) const;

  Hub& hub_;
  HttpServer& server_;
  GroundStationStats stats_;
  std::map<WebClientId, SourceId> sources_;  // each open page's pilot source
};

}  // namespace swiftlet::ground
