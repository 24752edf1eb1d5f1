// DroneLink: the drone's side of the link, run by the communication task (core 0 on the S3, the
// comms thread in `swiftlet sim`). Each poll it drains the socket -- validating, authenticating
// and dispatching every datagram, counting each rejection by reason -- publishes the newest
// command to the control task through the wait-free buffer (feeding the failsafe timer with its
// arrival time), forwards parameter requests through a wait-free queue, and sends telemetry at
// its rate, parameter answers, a heartbeat each second and a StatusText whenever the flight
// state changes or arming is refused, to the last authenticated sender.
//
// The parameter table belongs to the control task: serve_parameters() (below) serves the queue
// there, a few requests per tick, so gains change between control steps, never during one.
#pragma once

#include <array>
#include <cstdint>

#include "swiftlet/exchange/spsc_queue.h"
#include "swiftlet/exchange/triple_buffer.h"
#include "swiftlet/flight/flight_telemetry.h"
#include "swiftlet/flight/pilot_command.h"
#include "swiftlet/hal/udp.h"
#include "swiftlet/link/authenticator.h"
#include "swiftlet/link/protocol.h"
#include "swiftlet/params/parameters.h"

namespace swiftlet::link {

struct ParamRequest {
  enum class Kind : std::uint8_t { kGet, kSet } kind = Kind::kGet;
  std::uint16_t index = 0xFFFF;
  char name[kMaxNameLength + 1] = {};
  float value = 0.0f;
};

using ParamRequestQueue = SpscQueue<ParamRequest, 32>;
using ParamReplyQueue = SpscQueue<ParamValueMessage, 32>;

struct DroneLinkSettings {
  bool require_signing = true;
  float telemetry_hz = 50.0f;
  hal::Endpoint ground;  // fixed ground station; invalid: reply to the last authenticated sender
  // Signing counters continue from here (first packet: counter_start + 1). It must exceed every
  // counter used with this key before, or the peer rejects the packets as replays: the host uses
  // microseconds since 1970 x 1024; the ESP32-S3 a boot count kept in NVS, shifted left by 40.
  std::uint64_t counter_start = 0;
};

struct DroneLinkStats {
  std::uint32_t received = 0;  // accepted datagrams
  std::uint32_t rejected = 0;
  std::array<std::uint32_t, kLinkErrorCount> by_reason{};
  std::uint32_t telemetry_sent = 0;
  std::uint32_t send_failures = 0;
  std::uint32_t param_requests_dropped = 0;  // queue full
};

class DroneLink {
 public:
  DroneLink(hal::Udp& udp, const MessageAuthenticator& mac, TripleBuffer<PilotCommand>& commands,
            TripleBuffer<FlightTelemetry>& telemetry, ParamRequestQueue& requests,
            ParamReplyQueue& replies, const DroneLinkSettings& settings = {});

  // Drains the socket and sends what is due. Never blocks.
  void poll(std::uint64_t now_us, const PortReadings& port = {});

  const DroneLinkStats& stats() const { return stats_; }
  hal::Endpoint peer() const { return peer_; }
  // The newest snapshot this link has taken from the control task (the status LED reads it).
  const FlightTelemetry& latest_telemetry() const { return latest_; }

 private:
  void handle(const std::uint8_t* data, std::size_t size, const hal::Endpoint& from, std::uint64_t now_us);
  void reject(LinkError e);
  bool send(MessageType type, const std::uint8_t* payload, std::size_t size, std::uint64_t now_us);
  void continue_listing();
  void queue_request(ParamRequest::Kind kind, std::uint16_t index, const char* name, float value);
  void report_state_changes(std::uint64_t now_us);
  void send_text(std::uint8_t severity, const char* a, const char* b, std::uint64_t now_us);

  hal::Udp& udp_;
  const MessageAuthenticator& mac_;
  TripleBuffer<PilotCommand>& commands_;
  TripleBuffer<FlightTelemetry>& telemetry_;
  ParamRequestQueue& requests_;
  ParamReplyQueue& replies_;
  DroneLinkSettings s_;
  ReplayWindow window_;
  DroneLinkStats stats_;
  hal::Endpoint peer_;
  std::uint64_t next_telemetry_us_ = 0;
  std::uint64_t telemetry_period_us_ = 20000;
  std::uint64_t last_command_us_ = 0;
  PacketSealer sealer_;
  int listing_next_ = -1;  // ParamList in progress: next index to request (-1: none)
  std::uint64_t next_heartbeat_us_ = 0;
  bool reported_ = false;  // a state has been reported to the current peer
  FlightState reported_state_ = FlightState::kDisarmed;
  ArmRefusal reported_refusal_ = ArmRefusal::kNone;
  FlightTelemetry latest_;
  std::uint8_t rx_[kMaxPacket + 1];
  std::uint8_t tx_[kMaxPacket];
};

// The control task's half of the parameter service: answers up to `budget` queued requests.
void serve_parameters(ParamRequestQueue& requests, ParamReplyQueue& replies, ParameterTable& table,
                      int budget = 4);

}  // namespace swiftlet::link
