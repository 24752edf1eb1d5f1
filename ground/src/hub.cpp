#include "swiftlet/ground/hub.h"

#include <algorithm>

namespace swiftlet::ground {

const char* to_string(SourceKind k) {
  switch (k) {
    case SourceKind::kPage:
      return "page";
    case SourceKind::kRos:
      return "ROS";
    case SourceKind::kMavlink:
      return "MAVLink";
    case SourceKind::kScript:
      return "script";
  }
  return "?";
}

Hub::Hub(GroundLink& link, Clock clock, HubSettings s)
    : link_(link), clock_(std::move(clock)), s_(s), gate_(s.gate) {}

template <typename F>
void Hub::each_listener(F&& f) {
  const std::vector<HubListener*> listeners = listeners_;  // one may remove itself meanwhile
  for (HubListener* l : listeners) f(*l);
}

void Hub::add_listener(HubListener* l) {
  if (std::find(listeners_.begin(), listeners_.end(), l) == listeners_.end())
    listeners_.push_back(l);
}

void Hub::remove_listener(HubListener* l) {
  listeners_.erase(std::remove(listeners_.begin(), listeners_.end(), l), listeners_.end());
}

SourceId Hub::open_source(SourceKind kind) {
  const SourceId id = next_source_++;
  sources_[id] = kind;
  return id;
}

void Hub::close_source(SourceId id) {
  sources_.erase(id);
  gate_.on_disconnect(id);
}

SourceKind Hub::kind_of(SourceId id) const {
  const auto it = sources_.find(id);
  return it == sources_.end() ? SourceKind::kPage : it->second;
}

InputResult Hub::pilot_input(SourceId id, const PilotInput& in) {
  if (sources_.count(id) == 0) return InputResult::kNotPilot;  // closed, or never opened
  return gate_.on_input(id, in, clock_());
}

void Hub::kill(SourceId id) { gate_.on_kill(id, clock_()); }

bool Hub::connected() {
  if (link_.has_session()) return true;
  ++stats_.refused_not_connected;
  return false;
}

bool Hub::list_params() { return connected() && link_.list_params(clock_()); }

bool Hub::get_param(const std::string& name) {
  return connected() && link_.get_param(name.c_str(), clock_());
}

bool Hub::set_param(const std::string& name, float value) {
  return connected() && link_.set_param(name.c_str(), value, clock_());
}

bool Hub::frames_wanted() const {
  return std::any_of(listeners_.begin(), listeners_.end(),
                     [](const HubListener* l) { return l->wants_frames(); });
}

void Hub::publish_frame(std::shared_ptr<const MjpegFrame> frame) {
  ++stats_.frames;
  each_listener([&](HubListener& l) {
    if (l.wants_frames()) l.on_frame(frame);
  });
}

void Hub::tick() {
  const std::uint64_t now = clock_();
  if (now >= next_heartbeat_us_) {
    link_.send_heartbeat(now);
    next_heartbeat_us_ = now + s_.heartbeat_period_us;
  }
  link_.poll(now);
  for (const link::ParamValueMessage& v : link_.take_param_values()) {
    each_listener([&](HubListener& l) { l.on_param_value(v); });
  }
  for (const link::StatusTextMessage& m : link_.take_status_texts()) {
    each_listener([&](HubListener& l) { l.on_status_text(m); });
  }
  if (now >= next_command_us_) {
    // On the 20 ms grid, not 20 ms after a late tick (that ran at 48 Hz); after a long stall,
    // a fresh start rather than a burst.
    next_command_us_ = now - next_command_us_ > s_.command_period_us
                           ? now + s_.command_period_us
                           : next_command_us_ + s_.command_period_us;
    if (const auto c = gate_.command(now)) {
      if (link_.send_command(*c, now)) {
        ++stats_.commands_sent;
        const std::uint64_t input_us = gate_.input_us();
        if (input_us != 0 && input_us != last_input_flown_us_ && now >= input_us) {
          last_input_flown_us_ = input_us;
          input_to_command_.add(now - input_us);
          stats_.input_to_command_p50_us = input_to_command_.percentile(0.5);
          stats_.input_to_command_p99_us = input_to_command_.percentile(0.99);
        }
      }
    }
  }
  const std::uint32_t packets = link_.stats().telemetry;
  if (now - rate_window_start_us_ >= 1'000'000) {
    stats_.link_rx_hz = static_cast<double>(packets - rate_window_packets_) * 1e6 /
                        static_cast<double>(now - rate_window_start_us_);
    rate_window_start_us_ = now;
    rate_window_packets_ = packets;
  }
  for (const ReceivedTelemetry& r : link_.take_telemetry()) {
    ++stats_.snapshots;
    each_listener([&](HubListener& l) { l.on_telemetry(r); });
  }
}

}  // namespace swiftlet::ground
