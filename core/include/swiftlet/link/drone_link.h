// DroneLink: the drone's side of the link, run by the communication task (core 0 on the S3, the
// comms thread in `swiftlet sim`). Each poll it drains the socket -- validating, authenticating
// and dispatching every datagram, counting each rejection by reason -- publishes the pilot's
// newest command to the control task through the wait-free buffer (feeding the failsafe timer
// with its arrival time), forwards parameter requests through a wait-free queue, and sends
// telemetry at its rate, parameter answers, a heartbeat each second and a StatusText whenever
// the flight state changes or arming is refused.
//
// Several ground programs at once (the page, `swiftlet link status`, a recorder): each has its
// own anti-replay window (SenderTable, by the sender id inside the signed header). Telemetry,
// parameter values and texts go to every ground program heard from in the last kPeerTimeoutUs
// (at most SenderTable::kCapacity); one signed datagram serves them all.
//
// One pilot (docs/protocol.md, "Who flies"): the first sender of a command flies; another takes
// over only once the pilot's newest command is older than pilot_timeout_us (the failsafe's
// fs.timeout), and is told so in a StatusText until then. A kill is obeyed from any sender.
//
// Replays after a reboot: the drone draws a random `session` at boot and announces it in every
// datagram; a ground datagram naming another session is authentic but old, refused
// (kWrongSession) and answered with a heartbeat so a live ground program learns the new session.
//
// Parameter requests go to the parameter service (params/parameter_service.h) through a queue,
// its answers come back through another; the link only frames them.
#pragma once

#include <array>
#include <cstdint>

#include "swiftlet/exchange/triple_buffer.h"
#include "swiftlet/flight/flight_telemetry.h"
#include "swiftlet/flight/pilot_command.h"
#include "swiftlet/hal/udp.h"
#include "swiftlet/link/authenticator.h"
#include "swiftlet/link/messages.h"
#include "swiftlet/link/param_requests.h"
#include "swiftlet/link/sender_table.h"

namespace swiftlet::link {

struct DroneLinkSettings {
  bool require_signing = true;
  float telemetry_hz = 50.0f;
  hal::Endpoint ground;  // fixed ground station; invalid: every ground program heard lately
  // This boot's session, random and non-zero (the S3: esp_random(); the sim: the OS's RNG).
  std::uint32_t session = 1;
  // A pilot's authority lapses when its newest command is this old (fs.timeout at boot).
  std::uint64_t pilot_timeout_us = 500'000;
  // Signing counters continue from here (first packet: counter_start + 1). It must exceed every
  // counter used with this key before, or the peer rejects the packets as replays: the host uses
  // microseconds since 1970 x 1024; the ESP32-S3 a boot count kept in NVS, shifted left by 40.
  std::uint64_t counter_start = 0;
};

struct DroneLinkStats {
  std::uint32_t received = 0;  // accepted datagrams
  std::uint32_t rejected = 0;
  std::array<std::uint32_t, kLinkErrorCount> by_reason{};
  std::uint32_t telemetry_sent = 0;  // telemetry datagrams, one per recipient
  std::uint32_t send_failures = 0;
  std::uint32_t param_requests_dropped = 0;  // queue full
  std::uint32_t commands_not_pilot = 0;      // authentic commands from a ground program not flying
  std::uint32_t pilot_changes = 0;
  std::uint32_t sender_evictions = 0;  // a ninth ground program pushed the least recent out
  std::uint32_t session_answers = 0;   // heartbeats sent to announce this boot's session
  std::uint32_t hellos = 0;  // authentic heartbeats with session 0: a program not yet connected
};

class DroneLink {
 public:
  DroneLink(hal::Udp& udp, const MessageAuthenticator& mac, TripleBuffer<PilotCommand>& commands,
            TripleBuffer<FlightTelemetry>& telemetry, ParamRequestQueue& requests,
            ParamReplyQueue& replies, const DroneLinkSettings& settings = {});

  // Drains the socket and sends what is due. Never blocks.
  void poll(std::uint64_t now_us, const PortReadings& port = {});

  // A ground program is "live" -- gets telemetry -- this long after its last valid datagram.
  static constexpr std::uint64_t kPeerTimeoutUs = 3'000'000;

  const DroneLinkStats& stats() const { return stats_; }
  // Where video goes: the most recently heard live ground program whose heartbeat asks for it
  // (the ground station; not a CLI). Invalid when none.
  hal::Endpoint video_destination() const;
  // Ground programs heard within kPeerTimeoutUs of the last poll.
  int live_peers() const;
  // fs.timeout once the parameters are loaded (they may come from storage after construction).
  void set_pilot_timeout_us(std::uint64_t us) { s_.pilot_timeout_us = us; }
  // A StatusText from the drone's other parts (the camera's rate) to every ground program;
  // syslog severity (4 warning, 6 info).
  void announce(std::uint8_t severity, const char* text, std::uint64_t now_us) {
    send_text(nullptr, severity, text, now_us);
  }
  // The newest snapshot this link has taken from the control task (the status LED reads it).
  const FlightTelemetry& latest_telemetry() const { return latest_; }

 private:
  struct GroundPeer {
    hal::Endpoint endpoint;
    std::uint64_t last_heard_us = 0;
    std::uint64_t last_refusal_text_us = 0;
    bool wants_video = false;
    bool told_refusal = false;  // "not the pilot" has been said (at last_refusal_text_us)
    bool told_state = false;    // has heard the current state since it joined
  };
  void handle(const std::uint8_t* data, std::size_t size, const hal::Endpoint& from,
              std::uint64_t now_us);
  void reject(LinkError e);
  int admit_sender(const Header& h, const hal::Endpoint& from, std::uint64_t now_us);
  void take_command(const Header& h, const CommandMessage& c, int slot, std::uint64_t now_us);
  bool is_live(int slot) const;
  // Seals once and sends to `to`, or (nullptr) to every recipient: the fixed ground, or every
  // live peer.
  void send(const hal::Endpoint* to, MessageType type, const std::uint8_t* payload,
            std::size_t size, std::uint64_t now_us);
  void answer_session(const hal::Endpoint& to, std::uint64_t now_us);
  void send_heartbeat(const hal::Endpoint* to, std::uint64_t now_us);
  void continue_listing();
  void queue_request(ParamRequest::Kind kind, std::uint16_t index, const char* name, float value);
  void report_state_changes(std::uint64_t now_us);
  // Text to every recipient (to == nullptr) or to one.
  void send_text(const hal::Endpoint* to, std::uint8_t severity, const char* text,
                 std::uint64_t now_us);
  bool has_recipients() const;

  hal::Udp& udp_;
  const MessageAuthenticator& mac_;
  TripleBuffer<PilotCommand>& commands_;
  TripleBuffer<FlightTelemetry>& telemetry_;
  ParamRequestQueue& requests_;
  ParamReplyQueue& replies_;
  DroneLinkSettings s_;
  SenderTable senders_;
  GroundPeer peers_[SenderTable::kCapacity] = {};  // by SenderTable slot
  DroneLinkStats stats_;
  std::uint64_t now_us_ = 0;  // of the current poll
  std::uint64_t next_telemetry_us_ = 0;
  std::uint64_t telemetry_period_us_ = 20000;
  bool has_pilot_ = false;
  std::uint32_t pilot_ = 0;
  std::uint64_t last_command_us_ = 0;  // the pilot's newest
  std::uint64_t kill_until_us_ = 0;    // a kill is repeated into every command until then
  std::uint64_t answer_period_start_us_ = 0;
  int answers_in_period_ = 0;
  PacketSealer sealer_;
  int listing_next_ = -1;  // ParamList in progress: next index to request (-1: none)
  std::uint64_t next_heartbeat_us_ = 0;
  bool reported_ = false;  // a state has been reported since boot
  FlightState reported_state_ = FlightState::kDisarmed;
  ArmRefusal reported_refusal_ = ArmRefusal::kNone;
  FlightTelemetry latest_;
  std::uint8_t rx_[kMaxPacket + 1];
  std::uint8_t tx_[kMaxPacket];
};

}  // namespace swiftlet::link
