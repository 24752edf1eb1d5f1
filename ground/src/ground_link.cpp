#include "swiftlet/ground/ground_link.h"

#include <cstring>

#include "key_file.h"

namespace swiftlet::ground {

using namespace swiftlet::link;

GroundLink::GroundLink(hal::Udp& udp, const MessageAuthenticator& mac, const hal::Endpoint& drone,
                       std::uint64_t counter_start, std::uint32_t sender_id)
    : udp_(udp),
      mac_(mac),
      drone_(drone),
      sender_id_(sender_id != 0 ? sender_id : ports::random_link_id()),
      sealer_(mac, counter_start, sender_id_, false) {}

bool GroundLink::send(MessageType type, const std::uint8_t* payload, std::size_t size,
                      std::uint64_t now_us) {
  last_send_us_ = now_us;
  const std::size_t total =
      sealer_.seal(type, payload, size, static_cast<std::uint32_t>(now_us), tx_, sizeof tx_);
  if (total == 0) return false;
  if (!udp_.send(drone_, tx_, total)) {
    ++stats_.send_failures;
    return false;
  }
  ++stats_.sent;
  return true;
}

bool GroundLink::send_command(const CommandMessage& c, std::uint64_t now_us) {
  if (!connected()) return false;
  std::uint8_t p[kCommandPayloadSize];
  return encode(c, p, sizeof p) > 0 && send(MessageType::kCommand, p, sizeof p, now_us);
}

bool GroundLink::send_heartbeat(std::uint64_t now_us) {
  HeartbeatMessage h;
  h.role = 1;
  h.state = wants_video_ ? kHeartbeatWantsVideo : 0;
  h.uptime_ms = static_cast<std::uint32_t>(now_us / 1000);
  std::uint8_t p[16];
  const std::size_t n = encode(h, p, sizeof p);
  return n > 0 && send(MessageType::kHeartbeat, p, n, now_us);
}

namespace {
template <typename T>
void keep(std::vector<T>& backlog, const T& item, std::uint32_t& dropped) {
  if (backlog.size() < GroundLink::kMaxBacklog) {
    backlog.push_back(item);
  } else {
    ++dropped;
  }
}
}  // namespace

bool GroundLink::connected() {
  if (has_session()) return true;
  ++stats_.not_connected;
  return false;
}

bool GroundLink::get_param(const char* name, std::uint64_t now_us) {
  if (!connected()) return false;
  ParamGetMessage g;
  if (!copy_name(g.name, name)) return false;
  std::uint8_t p[64];
  const std::size_t n = encode(g, p, sizeof p);
  return n > 0 && send(MessageType::kParamGet, p, n, now_us);
}

bool GroundLink::set_param(const char* name, float value, std::uint64_t now_us) {
  if (!connected()) return false;
  ParamSetMessage s;
  if (!copy_name(s.name, name)) return false;
  s.value = value;
  std::uint8_t p[64];
  const std::size_t n = encode(s, p, sizeof p);
  return n > 0 && send(MessageType::kParamSet, p, n, now_us);
}

bool GroundLink::list_params(std::uint64_t now_us) {
  return connected() && send(MessageType::kParamList, nullptr, 0, now_us);
}

void GroundLink::reject(LinkError e) {
  ++stats_.rejected;
  ++stats_.by_reason[static_cast<std::size_t>(e)];
}

int GroundLink::poll(std::uint64_t now_us) {
  int accepted = 0;
  hal::Endpoint from;
  for (;;) {
    const std::size_t n = udp_.receive(rx_, kMaxPacket, from);
    if (n == hal::kNoDatagram) break;
    if (n > kMaxPacket) {
      reject(LinkError::kTooLong);
      continue;
    }
    Header h;
    AdmissionPolicy policy;  // drone datagrams, always signed, any session (learnt from them)
    policy.from_drone = true;
    LinkError e = admit(rx_, n, mac_, senders_, policy, h);
    if (e == LinkError::kOk && h.sender != kDroneSender) e = LinkError::kOutOfRange;
    if (e != LinkError::kOk) {
      reject(e);
      continue;
    }
    const std::uint8_t* payload = rx_ + kHeaderSize;
    if (h.type == MessageType::kTelemetry) {
      TelemetryMessage t;
      e = decode(payload, h.payload_length, t);
      if (e == LinkError::kOk) {
        telemetry_ = t;
        ++stats_.telemetry;
        if (backlog_size_ == kTelemetryBacklog) {
          backlog_start_ = (backlog_start_ + 1) % kTelemetryBacklog;
          --backlog_size_;
          ++stats_.telemetry_overwritten;
        }
        backlog_[(backlog_start_ + backlog_size_++) % kTelemetryBacklog] = {t, now_us,
                                                                            h.timestamp_us};
      }
    } else if (h.type == MessageType::kParamValue) {
      ParamValueMessage v;
      e = decode(payload, h.payload_length, v);
      if (e == LinkError::kOk) keep(params_, v, stats_.dropped);
    } else if (h.type == MessageType::kStatusText) {
      StatusTextMessage t;
      e = decode(payload, h.payload_length, t);
      if (e == LinkError::kOk) keep(texts_, t, stats_.dropped);
    } else if (h.type == MessageType::kHeartbeat) {
      HeartbeatMessage hb;
      e = decode(payload, h.payload_length, hb);
      if (e == LinkError::kOk && hb.role != 0) e = LinkError::kWrongDirection;
      if (e == LinkError::kOk) ++heartbeats_;
    } else {
      e = LinkError::kUnknownType;
    }
    if (e != LinkError::kOk) {
      reject(e);
      continue;
    }
    senders_.accept(h.sender, h.counter);  // valid in every respect: now the window moves
    ++stats_.received;
    ++accepted;
    if (h.session != sealer_.session()) {  // first contact, or the drone rebooted: say hello
      drone_clock_.reset();                // a new boot's clock starts again
      sealer_.set_session(h.session);
      ++stats_.sessions;
      send_heartbeat(last_send_us_);
    }
    drone_clock_.observe(h.timestamp_us, now_us);
  }
  return accepted;
}

std::vector<ReceivedTelemetry> GroundLink::take_telemetry() {
  std::vector<ReceivedTelemetry> out;
  out.reserve(backlog_size_);
  for (std::size_t i = 0; i < backlog_size_; ++i)
    out.push_back(backlog_[(backlog_start_ + i) % kTelemetryBacklog]);
  backlog_start_ = backlog_size_ = 0;
  return out;
}

std::vector<StatusTextMessage> GroundLink::take_status_texts() {
  std::vector<StatusTextMessage> out;
  out.swap(texts_);
  return out;
}

std::vector<ParamValueMessage> GroundLink::take_param_values() {
  std::vector<ParamValueMessage> out;
  out.swap(params_);
  return out;
}

}  // namespace swiftlet::ground
