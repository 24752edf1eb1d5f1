#include "swiftlet/link/drone_link.h"

#include <cstring>
#include <initializer_list>

namespace swiftlet::link {

namespace {
constexpr int kMaxDatagramsPerPoll = 256;  // keeps telemetry on time under a flood
}  // namespace

DroneLink::DroneLink(hal::Udp& udp, const MessageAuthenticator& mac,
                     TripleBuffer<PilotCommand>& commands, TripleBuffer<FlightTelemetry>& telemetry,
                     ParamRequestQueue& requests, ParamReplyQueue& replies,
                     const DroneLinkSettings& settings)
    : udp_(udp),
      mac_(mac),
      commands_(commands),
      telemetry_(telemetry),
      requests_(requests),
      replies_(replies),
      s_(settings),
      sealer_(mac, settings.counter_start) {
  const float hz = settings.telemetry_hz > 0.0f ? settings.telemetry_hz : 50.0f;
  telemetry_period_us_ = static_cast<std::uint64_t>(1.0e6f / hz);
}

void DroneLink::reject(LinkError e) {
  ++stats_.rejected;
  ++stats_.by_reason[static_cast<std::size_t>(e)];
}

bool DroneLink::send(MessageType type, const std::uint8_t* payload, std::size_t size,
                     std::uint64_t now_us) {
  const hal::Endpoint to = s_.ground.valid() ? s_.ground : peer_;
  if (!to.valid()) return false;
  const std::size_t total =
      sealer_.seal(type, payload, size, static_cast<std::uint32_t>(now_us), tx_, sizeof tx_);
  if (total == 0) return false;
  if (!udp_.send(to, tx_, total)) {
    ++stats_.send_failures;
    return false;
  }
  return true;
}

void DroneLink::queue_request(ParamRequest::Kind kind, std::uint16_t index, const char* name,
                              float value) {
  ParamRequest r;
  r.kind = kind;
  r.index = index;
  copy_name(r.name, name);
  r.value = value;
  if (!requests_.push(r)) ++stats_.param_requests_dropped;
}

void DroneLink::handle(const std::uint8_t* data, std::size_t size, const hal::Endpoint& from,
                       std::uint64_t now_us) {
  Header h;
  LinkError e = admit(data, size, mac_, window_, s_.require_signing, h);
  if (e != LinkError::kOk) return reject(e);
  const std::uint8_t* payload = data + kHeaderSize;
  switch (h.type) {
    case MessageType::kCommand: {
      CommandMessage c;
      e = decode(payload, h.payload_length, c);
      if (e != LinkError::kOk) return reject(e);
      PilotCommand p;
      p.throttle = c.throttle;
      p.roll = c.roll;
      p.pitch = c.pitch;
      p.yaw = c.yaw;
      p.mode = c.mode;
      p.arm = c.arm;
      p.kill = c.kill;
      p.received_us = now_us;
      p.sequence = h.sequence;
      commands_.write(p);
      last_command_us_ = now_us;
      break;
    }
    case MessageType::kParamGet: {
      ParamGetMessage g;
      e = decode(payload, h.payload_length, g);
      if (e != LinkError::kOk) return reject(e);
      queue_request(ParamRequest::Kind::kGet, g.index, g.name, 0.0f);
      break;
    }
    case MessageType::kParamSet: {
      ParamSetMessage m;
      e = decode(payload, h.payload_length, m);
      if (e != LinkError::kOk) return reject(e);
      queue_request(ParamRequest::Kind::kSet, 0xFFFF, m.name, m.value);
      break;
    }
    case MessageType::kParamList:
      if (h.payload_length != 0) return reject(LinkError::kBadLength);
      listing_next_ = 0;
      break;
    case MessageType::kHeartbeat: {
      HeartbeatMessage m;
      e = decode(payload, h.payload_length, m);
      if (e != LinkError::kOk) return reject(e);
      break;
    }
    default:
      return reject(LinkError::kUnknownType);  // drone -> ground messages are not accepted here
  }
  ++stats_.received;
  if (h.is_signed()) {  // answers go to whoever proved the key
    if (!(from == peer_)) reported_ = false;  // a new ground station hears the state afresh
    peer_ = from;
  }
}

void DroneLink::send_text(std::uint8_t severity, const char* a, const char* b, std::uint64_t now_us) {
  StatusTextMessage t;
  t.severity = severity;
  std::size_t n = 0;
  for (const char* part : {a, b}) {
    for (; *part != '\0' && n < kMaxStatusText; ++part) t.text[n++] = *part;
  }
  t.text[n] = '\0';
  std::uint8_t payload[kMaxStatusText + 2];
  const std::size_t size = encode(t, payload, sizeof payload);
  if (size > 0) send(MessageType::kStatusText, payload, size, now_us);
}

// Tells the ground station, in words, what changed: every state change, and each new reason an
// arming attempt is refused (syslog severities: 4 warning, 6 info).
void DroneLink::report_state_changes(std::uint64_t now_us) {
  const FlightTelemetry& f = latest_;
  if (!reported_ || f.state != reported_state_) {
    if (f.state == FlightState::kDisarmed && f.last_disarm != DisarmReason::kNone) {
      send_text(6, "DISARMED: ", to_string(f.last_disarm), now_us);
    } else if (f.state == FlightState::kFailsafe) {
      send_text(4, "FAILSAFE: ", "command link lost, levelling and descending", now_us);
    } else {
      send_text(6, to_string(f.state), "", now_us);
    }
    reported_state_ = f.state;
  }
  const bool refused = f.state == FlightState::kDisarmed && f.arm_refusal != ArmRefusal::kNone &&
                       f.arm_refusal != ArmRefusal::kNoLink;
  if (refused && (!reported_ || f.arm_refusal != reported_refusal_)) {
    send_text(4, "arming refused: ", to_string(f.arm_refusal), now_us);
  }
  reported_refusal_ = refused ? f.arm_refusal : ArmRefusal::kNone;
  reported_ = true;
}

void DroneLink::continue_listing() {
  while (listing_next_ >= 0 && listing_next_ < kParamCount) {
    ParamRequest r;
    r.kind = ParamRequest::Kind::kGet;
    r.index = static_cast<std::uint16_t>(listing_next_);
    if (!requests_.push(r)) return;  // resume next poll
    ++listing_next_;
  }
  listing_next_ = -1;
}

void DroneLink::poll(std::uint64_t now_us, const PortReadings& port) {
  hal::Endpoint from;
  for (int i = 0; i < kMaxDatagramsPerPoll; ++i) {
    const std::size_t n = udp_.receive(rx_, kMaxPacket, from);
    if (n == hal::kNoDatagram) break;
    if (n > kMaxPacket) {
      reject(LinkError::kTooLong);
      continue;
    }
    handle(rx_, n, from, now_us);
  }
  continue_listing();
  ParamValueMessage v;
  std::uint8_t payload[64];
  while (replies_.pop(v)) {
    const std::size_t n = encode(v, payload, sizeof payload);
    if (n > 0) send(MessageType::kParamValue, payload, n, now_us);
  }
  if (now_us >= next_telemetry_us_) {
    next_telemetry_us_ = now_us - next_telemetry_us_ > telemetry_period_us_ ? now_us + telemetry_period_us_
                                                                              : next_telemetry_us_ + telemetry_period_us_;
    telemetry_.read(latest_);
    if (peer_.valid() || s_.ground.valid()) report_state_changes(now_us);
    TelemetryMessage t;
    t.flight = latest_;
    t.port = port;
    t.link.received = stats_.received;
    t.link.rejected = stats_.rejected;
    const std::uint64_t age_ms = last_command_us_ == 0 ? 0xFFFF : (now_us - last_command_us_) / 1000;
    t.link.command_age_ms = static_cast<std::uint16_t>(age_ms > 0xFFFF ? 0xFFFF : age_ms);
    std::uint8_t buf[kTelemetryPayloadSize];
    const std::size_t n = encode(t, buf, sizeof buf);
    if (n > 0 && send(MessageType::kTelemetry, buf, n, now_us)) ++stats_.telemetry_sent;
  }
  if (now_us >= next_heartbeat_us_ && (peer_.valid() || s_.ground.valid())) {
    next_heartbeat_us_ = now_us + 1'000'000;
    HeartbeatMessage hb;
    hb.role = 0;
    hb.state = static_cast<std::uint8_t>(latest_.state);
    hb.uptime_ms = static_cast<std::uint32_t>(now_us / 1000);
    std::uint8_t buf[8];
    const std::size_t n = encode(hb, buf, sizeof buf);
    if (n > 0) send(MessageType::kHeartbeat, buf, n, now_us);
  }
}

void serve_parameters(ParamRequestQueue& requests, ParamReplyQueue& replies, ParameterTable& table,
                      int budget) {
  ParamRequest r;
  // Pop a request only when its answer has room: no request is ever lost.
  for (int i = 0; i < budget && replies.can_push() && requests.pop(r); ++i) {
    ParamValueMessage v;
    v.count = static_cast<std::uint16_t>(kParamCount);
    int index = r.index != 0xFFFF ? static_cast<int>(r.index) : find_param(r.name);
    if (index < 0 || index >= kParamCount) {
      v.index = 0xFFFF;  // unknown: the reply carries the name asked for and the error
      copy_name(v.name, r.name[0] != '\0' ? r.name : "?");
      v.result = ParamError::kUnknownName;
      replies.push(v);
      continue;
    }
    const auto id = static_cast<ParamId>(index);
    if (r.kind == ParamRequest::Kind::kSet) v.result = table.set(id, r.value);
    const ParamDef& d = param_def(id);
    v.index = static_cast<std::uint16_t>(index);
    copy_name(v.name, d.name);
    v.value = table.get(id);
    v.type = d.type;
    replies.push(v);
  }
}

}  // namespace swiftlet::link
