#include "swiftlet/ground/ground_station.h"

#include <nlohmann/json.hpp>

#include "swiftlet/ground/flight_log.h"
#include "swiftlet/ground/json_text.h"
#include "swiftlet/ground/page_messages.h"
#include "swiftlet/ground/telemetry_json.h"
#include "swiftlet/params/parameters.h"

namespace swiftlet::ground {

using nlohmann::json;

GroundStation::GroundStation(GroundLink& link, HttpServer& server, Clock clock, GroundStationSettings s)
    : link_(link), server_(server), clock_(std::move(clock)), s_(s), gate_(s.gate) {
  WebSocketHandlers h;
  h.on_open = [this](WebClientId id) {
    server_.send(id, json_text(json{{"t", "hello"}, {"client", id}, {"log_header", flight_log_header()}}));
  };
  h.on_message = [this](WebClientId id, std::string_view text) { on_message(id, text); };
  h.on_close = [this](WebClientId id) { gate_.on_disconnect(id); };
  server_.set_websocket_handlers(std::move(h));
}

GroundStation::~GroundStation() { server_.set_websocket_handlers({}); }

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
  const std::uint64_t now = clock_();
  if (const auto* pilot = std::get_if<PilotMessage>(&r.message)) {
    if (gate_.on_input(client, pilot->input, now) == InputResult::kBadValue) {
      refuse(client, "pilot input out of range (throttle 0..1, sticks -1..1)");
    }
  } else if (const auto* clock = std::get_if<ClockRequest>(&r.message)) {
    server_.send(client, json_text(json{{"t", "clock"}, {"page_ms", clock->page_ms}, {"gcs_us", now}}));
  } else if (std::holds_alternative<KillMessage>(r.message)) {
    gate_.on_kill(client, now);
    server_.broadcast(json_text(json{{"t", "status"}, {"severity", 1}, {"text", "KILL from page " + std::to_string(client)}}));
  } else if (!link_.has_session()) {
    refuse(client, "the drone has not answered yet: parameters once it is connected");
  } else if (std::holds_alternative<ParamListRequest>(r.message)) {
    link_.list_params(now);
  } else if (const auto* get = std::get_if<ParamGetRequest>(&r.message)) {
    link_.get_param(get->name.c_str(), now);
  } else if (const auto* set = std::get_if<ParamSetRequest>(&r.message)) {
    link_.set_param(set->name.c_str(), set->value, now);
  }
}

void GroundStation::forward_replies() {
  for (const link::ParamValueMessage& v : link_.take_param_values()) {
    json j = {{"t", "param"},          {"index", v.index}, {"count", v.count},
              {"name", v.name},        {"value", v.value}, {"type", to_string(v.type)},
              {"result", to_string(v.result)}};
    // What the drone's own table says (not this build's: the two may differ).
    if (v.index != 0xFFFF) {
      j["default"] = v.default_value;
      j["min"] = v.min;
      j["max"] = v.max;
      j["unit"] = v.unit;
      j["description"] = v.description;
    }
    server_.broadcast(json_text(j));
  }
  for (const link::StatusTextMessage& m : link_.take_status_texts()) {
    server_.broadcast(json_text(json{{"t", "status"}, {"severity", m.severity}, {"text", m.text}}));
  }
}

void GroundStation::publish_telemetry(std::uint64_t now, const VideoSummary* video) {
  const std::uint32_t packets = link_.stats().telemetry;
  if (now - rate_window_start_us_ >= 1'000'000) {
    stats_.link_rx_hz = static_cast<double>(packets - rate_window_packets_) * 1e6 /
                        static_cast<double>(now - rate_window_start_us_);
    rate_window_start_us_ = now;
    rate_window_packets_ = packets;
  }
  // Every snapshot, each in its own message, even when two arrived in one tick: the page's
  // recorder writes them all (the server batches what a page has not read yet).
  for (const ReceivedTelemetry& r : link_.take_telemetry()) {
    server_.publish_telemetry(std::make_shared<const std::string>(json_text(snapshot_json(r, now, video))));
    ++stats_.telemetry_published;
  }
}

nlohmann::json GroundStation::snapshot_json(const ReceivedTelemetry& r, std::uint64_t now, const VideoSummary* video) const {
  json j = telemetry_to_json(r.message);
  j["t"] = "telemetry";
  j["log"] = flight_log_fields(r.message);  // the page's recorder writes it as it is
  j["time_ms"] = static_cast<double>(r.received_us) / 1000.0;
  j["pilot"] = {{"client", gate_.pilot()}, {"live", gate_.live(now)}};
  // Who the drone obeys: this station, another ground program (a CLI script), or nobody yet.
  const link::LinkStats& dl = r.message.link;
  const bool this_station = dl.has_pilot && dl.pilot == link_.sender_id();
  j["drone_pilot"] = !dl.has_pilot ? "none" : (this_station ? "this station" : "another ground program");
  const GroundLinkStats& ls = link_.stats();
  j["gcs"] = {{"link_rx_hz", stats_.link_rx_hz},
              {"link_rejected", ls.rejected},
              {"commands_sent", stats_.commands_sent},
              {"commands_withheld", gate_.stats().withheld},
              {"page_refused", stats_.page_refused}};
  if (video != nullptr) {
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
        video->capture_latency_p50_us > 0 ? json(static_cast<double>(video->capture_latency_p50_us) / 1000.0) : json();
    j["video"]["sent_fps"] = video->sent_fps;
  }
  return j;
}

void GroundStation::tick(const VideoSummary* video) {
  const std::uint64_t now = clock_();
  if (now >= next_heartbeat_us_) {
    link_.send_heartbeat(now);
    next_heartbeat_us_ = now + s_.heartbeat_period_us;
  }
  link_.poll(now);
  forward_replies();
  if (now >= next_command_us_) {
    // On the 20 ms grid, not 20 ms after a late tick (that ran at 48 Hz); after a long stall,
    // a fresh start rather than a burst.
    next_command_us_ = now - next_command_us_ > s_.command_period_us ? now + s_.command_period_us
                                                                     : next_command_us_ + s_.command_period_us;
    if (const auto c = gate_.command(now)) {
      if (link_.send_command(*c, now)) ++stats_.commands_sent;
    }
  }
  publish_telemetry(now, video);
}

}  // namespace swiftlet::ground
