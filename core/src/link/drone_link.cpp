#include "swiftlet/link/drone_link.h"

#include <cstring>
#include <initializer_list>

#include "swiftlet/params/parameters.h"

namespace swiftlet::link {

namespace {
constexpr int kMaxDatagramsPerPoll = 256;  // keeps telemetry on time under a flood
// A kill is written into every command for this long, so a command from the pilot arriving
// within one control period cannot overwrite it in the latest-wins buffer (>= 5 ticks at 100 Hz).
constexpr std::uint64_t kKillHoldUs = 50'000;
// Session answers: at most kSessionAnswerBurst per kSessionAnswerPeriodUs (40/s, ~2 KB/s), each
// no larger than the datagram it answers -- no amplifier for a spoofed source.
constexpr std::uint64_t kSessionAnswerPeriodUs = 100'000;
constexpr int kSessionAnswerBurst = 4;
constexpr std::uint64_t kRefusalTextPeriodUs = 1'000'000;  // "not the pilot", per sender

// "ground 1a2b3c4d": how a text names a ground program (its sender id).
void name_sender(char (&out)[16], std::uint32_t id) {
  static constexpr char kHex[] = "0123456789abcdef";
  const char prefix[] = "ground ";
  std::size_t n = 0;
  for (const char* c = prefix; *c != '\0'; ++c) out[n++] = *c;
  for (int shift = 28; shift >= 0; shift -= 4) out[n++] = kHex[(id >> shift) & 0xFu];
  out[n] = '\0';
}

// Concatenates parts into a StatusText's text, cut at kMaxStatusText.
void compose(char (&text)[kMaxStatusText + 1], std::initializer_list<const char*> parts) {
  std::size_t n = 0;
  for (const char* part : parts) {
    for (; *part != '\0' && n < kMaxStatusText; ++part) text[n++] = *part;
  }
  text[n] = '\0';
}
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
      sealer_(mac, settings.counter_start, kDroneSender, true) {
  if (s_.session == 0) s_.session = 1;  // 0 means "not yet known" on the ground
  sealer_.set_session(s_.session);
  const float hz = settings.telemetry_hz > 0.0f ? settings.telemetry_hz : 50.0f;
  telemetry_period_us_ = static_cast<std::uint64_t>(1.0e6f / hz);
}

void DroneLink::reject(LinkError e) {
  ++stats_.rejected;
  ++stats_.by_reason[static_cast<std::size_t>(e)];
}

bool DroneLink::is_live(int slot) const {
  return senders_.used(slot) && peers_[slot].endpoint.valid() &&
         now_us_ - peers_[slot].last_heard_us <= kPeerTimeoutUs;
}

int DroneLink::live_peers() const {
  int n = 0;
  for (int i = 0; i < SenderTable::kCapacity; ++i) n += is_live(i) ? 1 : 0;
  return n;
}

bool DroneLink::has_recipients() const { return s_.ground.valid() || live_peers() > 0; }

hal::Endpoint DroneLink::video_destination() const {
  int best = -1;
  for (int i = 0; i < SenderTable::kCapacity; ++i) {
    if (is_live(i) && peers_[i].wants_video &&
        (best < 0 || peers_[i].last_heard_us > peers_[best].last_heard_us)) {
      best = i;
    }
  }
  return best < 0 ? hal::Endpoint{} : peers_[best].endpoint;
}

void DroneLink::send(const hal::Endpoint* to, MessageType type, const std::uint8_t* payload,
                     std::size_t size, std::uint64_t now_us) {
  const std::size_t total =
      sealer_.seal(type, payload, size, static_cast<std::uint32_t>(now_us), tx_, sizeof tx_);
  if (total == 0) return;
  auto one = [&](const hal::Endpoint& at) {
    if (!udp_.send(at, tx_, total)) {
      ++stats_.send_failures;
    } else if (type == MessageType::kTelemetry) {
      ++stats_.telemetry_sent;
    }
  };
  if (to != nullptr) return one(*to);
  if (s_.ground.valid()) return one(s_.ground);
  for (int i = 0; i < SenderTable::kCapacity; ++i) {
    if (is_live(i)) one(peers_[i].endpoint);
  }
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

void DroneLink::send_heartbeat(const hal::Endpoint* to, std::uint64_t now_us) {
  HeartbeatMessage hb;
  hb.role = 0;
  hb.state = static_cast<std::uint8_t>(latest_.state);
  hb.uptime_ms = static_cast<std::uint32_t>(now_us / 1000);
  std::uint8_t buf[8];
  const std::size_t n = encode(hb, buf, sizeof buf);
  if (n > 0) send(to, MessageType::kHeartbeat, buf, n, now_us);
}

// An authentic datagram for another session: a ground program that has not heard this boot yet
// (or a replay). Tell whoever sent it which session is current.
void DroneLink::answer_session(const hal::Endpoint& to, std::uint64_t now_us) {
  if (answers_in_period_ == 0 || now_us - answer_period_start_us_ >= kSessionAnswerPeriodUs) {
    answer_period_start_us_ = now_us;
    answers_in_period_ = 0;
  }
  if (answers_in_period_ >= kSessionAnswerBurst) return;
  ++answers_in_period_;
  ++stats_.session_answers;
  send_heartbeat(&to, now_us);
}

// Records a fully valid datagram's counter and its sender's address; returns the sender's slot,
// -1 for an unsigned datagram (signing off): only a proven key holder is sent anything.
int DroneLink::admit_sender(const Header& h, const hal::Endpoint& from, std::uint64_t now_us) {
  if (!h.is_signed()) return -1;
  const SenderTable::Accepted a = senders_.accept(h.sender, h.counter);
  stats_.sender_evictions = senders_.evictions();
  GroundPeer& p = peers_[a.slot];
  if (a.is_new) p = GroundPeer{};
  p.endpoint = from;  // the newest address a proven sender used (it may roam)
  p.last_heard_us = now_us;
  return a.slot;
}

void DroneLink::take_command(const Header& h, const CommandMessage& c, int slot,
                             std::uint64_t now_us) {
  const bool pilot_live = has_pilot_ && now_us - last_command_us_ <= s_.pilot_timeout_us;
  if (c.kill) kill_until_us_ = now_us + kKillHoldUs;
  if (pilot_live && h.sender != pilot_ && !c.kill) {
    ++stats_.commands_not_pilot;
    if (slot < 0) return;
    GroundPeer& p = peers_[slot];
    if (!p.told_refusal || now_us - p.last_refusal_text_us >= kRefusalTextPeriodUs) {
      p.told_refusal = true;
      p.last_refusal_text_us = now_us;
      char who[16];
      name_sender(who, pilot_);
      char text[kMaxStatusText + 1];
      compose(text, {"not the pilot: ", who,
                     " is flying; you take over once its commands stop for fs.timeout"});
      send_text(&p.endpoint, 4, text, now_us);
    }
    return;
  }
  PilotCommand p;
  if (!pilot_live || h.sender == pilot_) {  // the pilot's own sticks
    if (!has_pilot_ || h.sender != pilot_) {
      has_pilot_ = true;
      pilot_ = h.sender;
      ++stats_.pilot_changes;
      char who[16];
      name_sender(who, pilot_);
      char text[kMaxStatusText + 1];
      compose(text, {"pilot: ", who, " has control"});
      send_text(nullptr, 6, text, now_us);
    }
    p.throttle = c.throttle;
    p.roll = c.roll;
    p.pitch = c.pitch;
    p.yaw = c.yaw;
    p.mode = c.mode;
    p.arm = c.arm;
    p.sequence = h.sequence;
    last_command_us_ = now_us;
  } else {  // a kill from a bystander: sticks centred, throttle cut, the pilot's freshness kept
    p.mode = c.mode;
    p.sequence = h.sequence;
  }
  p.kill = now_us < kill_until_us_;
  p.received_us = h.sender == pilot_ ? now_us : last_command_us_;
  commands_.write(p);
}

void DroneLink::handle(const std::uint8_t* data, std::size_t size, const hal::Endpoint& from,
                       std::uint64_t now_us) {
  Header h;
  AdmissionPolicy policy;
  policy.from_drone = false;
  policy.require_signing = s_.require_signing;
  policy.session = s_.session;
  LinkError e = admit(data, size, mac_, senders_, policy, h);
  if (e == LinkError::kWrongSession) {
    answer_session(from, now_us);
    if (h.session == 0 && h.type == MessageType::kHeartbeat) {  // a hello, not an error
      ++stats_.hellos;
      return;
    }
  }
  if (e != LinkError::kOk) return reject(e);
  const std::uint8_t* payload = data + kHeaderSize;
  // Decode first: only a datagram valid in every respect moves its sender's window.
  switch (h.type) {
    case MessageType::kCommand: {
      CommandMessage c;
      e = decode(payload, h.payload_length, c);
      if (e != LinkError::kOk) return reject(e);
      take_command(h, c, admit_sender(h, from, now_us), now_us);
      break;
    }
    case MessageType::kParamGet: {
      ParamGetMessage g;
      e = decode(payload, h.payload_length, g);
      if (e != LinkError::kOk) return reject(e);
      admit_sender(h, from, now_us);
      queue_request(ParamRequest::Kind::kGet, g.index, g.name, 0.0f);
      break;
    }
    case MessageType::kParamSet: {
      ParamSetMessage m;
      e = decode(payload, h.payload_length, m);
      if (e != LinkError::kOk) return reject(e);
      admit_sender(h, from, now_us);
      queue_request(ParamRequest::Kind::kSet, 0xFFFF, m.name, m.value);
      break;
    }
    case MessageType::kParamList:
      if (h.payload_length != 0) return reject(LinkError::kBadLength);
      admit_sender(h, from, now_us);
      listing_next_ = 0;
      break;
    case MessageType::kHeartbeat: {
      HeartbeatMessage m;
      e = decode(payload, h.payload_length, m);
      if (e != LinkError::kOk) return reject(e);
      if (m.role != 1) return reject(LinkError::kWrongDirection);  // the drone's own heartbeat
      const int slot = admit_sender(h, from, now_us);
      if (slot >= 0) peers_[slot].wants_video = (m.state & kHeartbeatWantsVideo) != 0;
      break;
    }
    default:
      return reject(LinkError::kUnknownType);  // admit() lets only ground -> drone types through
  }
  ++stats_.received;
}

void DroneLink::send_text(const hal::Endpoint* to, std::uint8_t severity, const char* text,
                          std::uint64_t now_us) {
  StatusTextMessage t;
  t.severity = severity;
  compose(t.text, {text});
  std::uint8_t payload[kMaxStatusText + 2];
  const std::size_t size = encode(t, payload, sizeof payload);
  if (size > 0) send(to, MessageType::kStatusText, payload, size, now_us);
}

// Tells the ground programs, in words, what changed: every state change, and each new reason an
// arming attempt is refused (syslog severities: 4 warning, 6 info). A ground program that joins
// later hears the current state once.
void DroneLink::report_state_changes(std::uint64_t now_us) {
  const FlightTelemetry& f = latest_;
  char text[kMaxStatusText + 1];
  std::uint8_t severity = 6;
  if (f.state == FlightState::kDisarmed && f.last_disarm != DisarmReason::kNone) {
    compose(text, {"DISARMED: ", to_string(f.last_disarm)});
  } else if (f.state == FlightState::kFailsafe) {
    severity = 4;
    compose(text, {"FAILSAFE: command link lost, levelling and descending"});
  } else {
    compose(text, {to_string(f.state)});
  }
  const bool changed = !reported_ || f.state != reported_state_;
  if (changed) send_text(nullptr, severity, text, now_us);
  for (int i = 0; i < SenderTable::kCapacity; ++i) {
    if (!is_live(i) || peers_[i].told_state) continue;
    if (!changed && !s_.ground.valid()) send_text(&peers_[i].endpoint, severity, text, now_us);
    peers_[i].told_state = true;
  }
  reported_state_ = f.state;
  const bool refused = f.state == FlightState::kDisarmed && f.arm_refusal != ArmRefusal::kNone &&
                       f.arm_refusal != ArmRefusal::kNoLink;
  if (refused && (!reported_ || f.arm_refusal != reported_refusal_)) {
    compose(text, {"arming refused: ", to_string(f.arm_refusal)});
    send_text(nullptr, 4, text, now_us);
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
  now_us_ = now_us;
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
  // The largest ParamValue: 2 + 2 + 25 + 4 + 2 + 12 + 21 + 161 + 5 = 234 bytes (the comms task's
  // stack is 8 KB on the S3: no kMaxPacket buffer here).
  std::uint8_t payload[256];
  while (replies_.pop(v)) {  // to everyone: every ground program's table stays current
    const std::size_t n = encode(v, payload, sizeof payload);
    if (n > 0) send(nullptr, MessageType::kParamValue, payload, n, now_us);
  }
  if (now_us >= next_telemetry_us_) {
    next_telemetry_us_ = now_us - next_telemetry_us_ > telemetry_period_us_
                             ? now_us + telemetry_period_us_
                             : next_telemetry_us_ + telemetry_period_us_;
    telemetry_.read(latest_);
    if (has_recipients()) report_state_changes(now_us);
    TelemetryMessage t;
    t.flight = latest_;
    t.port = port;
    t.link.received = stats_.received;
    t.link.rejected = stats_.rejected;
    const std::uint64_t age_ms = !has_pilot_ ? 0xFFFF : (now_us - last_command_us_) / 1000;
    t.link.command_age_ms = static_cast<std::uint16_t>(age_ms > 0xFFFF ? 0xFFFF : age_ms);
    t.link.has_pilot = has_pilot_;
    t.link.pilot = has_pilot_ ? pilot_ : 0;
    std::uint8_t buf[kTelemetryPayloadSize];
    const std::size_t n = encode(t, buf, sizeof buf);
    if (n > 0) send(nullptr, MessageType::kTelemetry, buf, n, now_us);
  }
  if (now_us >= next_heartbeat_us_ && has_recipients()) {
    next_heartbeat_us_ = now_us + 1'000'000;
    send_heartbeat(nullptr, now_us);
  }
}

}  // namespace swiftlet::link
