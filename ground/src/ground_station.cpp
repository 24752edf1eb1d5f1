#include "swiftlet/ground/ground_station.h"

#include <nlohmann/json.hpp>

#include "swiftlet/ground/flight_log.h"
#include "swiftlet/ground/json_text.h"
#include "swiftlet/ground/page_messages.h"
#include "swiftlet/ground/telemetry_json.h"

namespace swiftlet::ground {

using nlohmann::json;

GroundStation::GroundStation(Hub& hub, HttpServer& server) : hub_(hub), server_(server) {
  WebSocketHandlers h;
  h.on_open = [this](WebClientId id) {
    const SourceId source = hub_.open_source(SourceKind::kPage);
    sources_[id] = source;
    server_.send(id, json_text(json{
                         {"t", "hello"}, {"client", source}, {"log_header", flight_log_header()}}));
  };
  h.on_message = [this](WebClientId id, std::string_view text) { on_message(id, text); };
  h.on_close = [this](WebClientId id) {
    const auto it = sources_.find(id);
    if (it == sources_.end()) return;
    hub_.close_source(it->second);
    sources_.erase(it);
  };
  server_.set_websocket_handlers(std::move(h));
  hub_.add_listener(this);
}

GroundStation::~GroundStation() {
  hub_.remove_listener(this);
  server_.set_websocket_handlers({});
  for (const auto& [client, source] : sources_) hub_.close_source(source);
}

SourceId GroundStation::source_of(WebClientId client) const {
  const auto it = sources_.find(client);
  return it == sources_.end() ? kNoClient : it->second;
}

void GroundStation::refuse(WebClientId client, const std::string& why) {
  ++stats_.page_refused;
  server_.send(client, json_text(json{{"t", "error"}, {"why", why}}));
}

void GroundStation::on_message(WebClientId client, std::string_view text) {
  ++stats_.page_messages;
  const PageMessageResult r = parse_page_message(text);
  if (!r.ok) {
    refuse(client, r.error);
    return;
  }
  const SourceId source = source_of(client);
  if (const auto* pilot = std::get_if<PilotMessage>(&r.message)) {
    if (hub_.pilot_input(source, pilot->input) == InputResult::kBadValue) {
      refuse(client, "pilot input out of range (throttle 0..1, sticks -1..1)");
    }
  } else if (const auto* clock = std::get_if<ClockRequest>(&r.message)) {
    server_.send(client, json_text(json{
                             {"t", "clock"}, {"page_ms", clock->page_ms}, {"gcs_us", hub_.now()}}));
  } else if (std::holds_alternative<KillMessage>(r.message)) {
    hub_.kill(source);
    server_.broadcast(json_text(json{
        {"t", "status"}, {"severity", 1}, {"text", "KILL from page " + std::to_string(source)}}));
  } else if (!hub_.connected_to_drone()) {
    refuse(client, "the drone has not answered yet: parameters once it is connected");
  } else if (std::holds_alternative<ParamListRequest>(r.message)) {
    hub_.list_params();
  } else if (const auto* get = std::get_if<ParamGetRequest>(&r.message)) {
    hub_.get_param(get->name);
  } else if (const auto* set = std::get_if<ParamSetRequest>(&r.message)) {
    hub_.set_param(set->name, set->value);
  }
}

void GroundStation::on_param_value(const link::ParamValueMessage& v) {
  json j = {{"t", "param"},
            {"index", v.index},
            {"count", v.count},
            {"name", v.name},
            {"value", v.value},
            {"type", to_string(v.type)},
            {"result", to_string(v.result)}};
  // What the drone's own table says (not this build's: the two may differ).
  if (v.index != 0xFFFF) {
    j["default"] = v.default_value;
    j["min"] = v.min;
    j["max"] = v.max;
    j["unit"] = v.unit;
    j["description"] = v.description;
    j["boot_only"] = v.boot_only;  // value is for the next start; running is what flies now
    j["running"] = v.running;
  }
  server_.broadcast(json_text(j));
}

void GroundStation::on_status_text(const link::StatusTextMessage& m) {
  server_.broadcast(json_text(json{{"t", "status"}, {"severity", m.severity}, {"text", m.text}}));
}

// Every snapshot, each in its own message, even when two arrived in one tick: the page's
// recorder writes them all (the server batches what a page has not read yet).
void GroundStation::on_telemetry(const ReceivedTelemetry& r) {
  server_.publish_telemetry(std::make_shared<const std::string>(json_text(snapshot_json(r))));
  ++stats_.telemetry_published;
}

bool GroundStation::wants_frames() const { return server_.stats().mjpeg_clients > 0; }

void GroundStation::on_frame(const std::shared_ptr<const MjpegFrame>& frame) {
  server_.publish_frame(frame);
}

json GroundStation::snapshot_json(const ReceivedTelemetry& r) const {
  json j = telemetry_to_json(r.message);
  j["t"] = "telemetry";
  j["log"] = flight_log_fields(r.message);  // the page's recorder writes it as it is
  j["time_ms"] = static_cast<double>(r.received_us) / 1000.0;
  j["pilot"] = {{"client", hub_.pilot()},
                {"live", hub_.pilot_live()},
                {"kind", to_string(hub_.kind_of(hub_.pilot()))}};
  // Who the drone obeys: this station, another ground program (a CLI script), or nobody yet.
  const link::LinkStats& dl = r.message.link;
  const bool this_station = dl.has_pilot && dl.pilot == hub_.link().sender_id();
  j["drone_pilot"] =
      !dl.has_pilot ? "none" : (this_station ? "this station" : "another ground program");
  const GroundLinkStats& ls = hub_.link().stats();
  j["gcs"] = {{"link_rx_hz", hub_.stats().link_rx_hz},
              {"link_rejected", ls.rejected},
              {"commands_sent", hub_.stats().commands_sent},
              {"commands_withheld", hub_.gate().stats().withheld},
              {"page_refused", stats_.page_refused}};
  if (const VideoSummary* video = hub_.video()) {
    const VideoStats& v = video->stats;
    j["video"] = {{"frames_shown", v.frames_shown},
                  {"frames_concealed", v.frames_concealed},
                  {"frames_dropped", v.frames_dropped},
                  {"concealed_percent", v.concealed_percent()},
                  {"frames_wrong_size", video->decoder.wrong_size},
                  {"frames_over_rate", v.frames_over_rate},
                  {"latency_p50_ms", static_cast<double>(video->latency_p50_us) / 1000.0}};
    // Camera to shown here, on the drone's clock mapped to this one (drone_clock.h); null until
    // the clock is known.
    j["video"]["capture_latency_p50_ms"] =
        video->capture_latency_p50_us > 0
            ? json(static_cast<double>(video->capture_latency_p50_us) / 1000.0)
            : json();
    j["video"]["sent_fps"] = video->sent_fps;
  }
  return j;
}

}  // namespace swiftlet::ground
