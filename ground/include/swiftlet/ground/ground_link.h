// GroundLink: a ground program's side of the link (`swiftlet gcs`, the `swiftlet link` client).
// Sends signed commands, heartbeats and parameter requests to one drone under its own random
// sender id; takes in telemetry, parameter values and texts, verifying each and counting
// rejections. It learns the drone's boot session from the drone's authentic datagrams (the
// first heartbeat answers a "hello" in about one round trip) and says hello again, at once,
// whenever the session changes (the drone rebooted). Commands wait until a session is known.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "swiftlet/ground/drone_clock.h"
#include "swiftlet/hal/udp.h"
#include "swiftlet/link/authenticator.h"
#include "swiftlet/link/messages.h"
#include "swiftlet/link/sender_table.h"

namespace swiftlet::ground {

struct GroundLinkStats {
  std::uint32_t sent = 0, send_failures = 0;
  std::uint32_t received = 0, rejected = 0;
  std::array<std::uint32_t, link::kLinkErrorCount> by_reason{};
  std::uint32_t telemetry = 0;
  std::uint32_t dropped = 0;        // accepted but discarded: the caller had not taken the backlog
  std::uint32_t not_connected = 0;  // commands and requests not sent: no drone session known yet
  std::uint32_t sessions = 0;       // drone sessions learnt (1 + reboots seen)
  // snapshots not taken before kTelemetryBacklog more came
  std::uint32_t telemetry_overwritten = 0;
};

// One telemetry snapshot as it arrived.
struct ReceivedTelemetry {
  link::TelemetryMessage message;
  std::uint64_t received_us = 0;  // the ground clock (poll's now_us)
  std::uint32_t drone_us = 0;     // the drone's clock when it sent it (header timestamp)
};

class GroundLink {
 public:
  // counter_start: as DroneLinkSettings::counter_start (the host uses unix microseconds x 1024,
  // so each new client continues above every earlier one with the same key).
  // sender_id: 0 draws a random non-zero id (std::random_device).
  GroundLink(hal::Udp& udp, const link::MessageAuthenticator& mac, const hal::Endpoint& drone,
             std::uint64_t counter_start, std::uint32_t sender_id = 0);

  // False (nothing sent, counted in not_connected) until the drone's session is known.
  bool send_command(const link::CommandMessage& c, std::uint64_t now_us);
  bool send_heartbeat(std::uint64_t now_us);
  // Heartbeats ask the drone for its video (the ground station's receiver; not a CLI).
  void set_wants_video(bool wants) { wants_video_ = wants; }
  std::uint32_t sender_id() const { return sender_id_; }
  bool has_session() const { return sealer_.session() != 0; }
  std::uint32_t session() const { return sealer_.session(); }
  // The header sequence of the newest datagram sent (the drone reports the pilot's as
  // command_sequence, which is how `swiftlet bench link` times a command).
  std::uint32_t last_sequence() const { return sealer_.last_sequence(); }
  // The drone's newest telemetry names this program as the pilot.
  bool is_pilot() const {
    return has_telemetry() && telemetry_.link.has_pilot && telemetry_.link.pilot == sender_id_;
  }
  // False (and nothing sent) for a name longer than link::kMaxNameLength, or before the drone's
  // session is known (has_session()).
  bool get_param(const char* name, std::uint64_t now_us);
  bool set_param(const char* name, float value, std::uint64_t now_us);
  bool list_params(std::uint64_t now_us);

  // Parameter values and status texts wait here until taken, at most this many of each; a
  // caller that never takes them loses what arrives beyond that, counted in stats().dropped.
  static constexpr std::size_t kMaxBacklog = 1024;

  // Takes in every pending datagram, which arrived by `now_us` (the caller's monotonic clock).
  // Returns how many were accepted.
  int poll(std::uint64_t now_us);

  bool has_telemetry() const { return stats_.telemetry > 0; }
  // The newest snapshot (what a display shows).
  const link::TelemetryMessage& telemetry() const { return telemetry_; }
  // Every snapshot since the last call, oldest first (what a recorder writes: two that arrive
  // in one poll are both here). The newest kTelemetryBacklog are kept; a caller that never
  // takes them loses only the oldest, counted in telemetry_overwritten.
  static constexpr std::size_t kTelemetryBacklog = 64;
  std::vector<ReceivedTelemetry> take_telemetry();
  // The drone's clock, from its authenticated datagrams; reset when its session changes.
  const DroneClock& drone_clock() const { return drone_clock_; }
  std::vector<link::ParamValueMessage> take_param_values();
  std::vector<link::StatusTextMessage> take_status_texts();
  std::uint32_t heartbeats() const { return heartbeats_; }
  const GroundLinkStats& stats() const { return stats_; }

 private:
  bool send(link::MessageType type, const std::uint8_t* payload, std::size_t size,
            std::uint64_t now_us);
  bool connected();  // has a session; counts not_connected otherwise
  void reject(link::LinkError e);

  hal::Udp& udp_;
  const link::MessageAuthenticator& mac_;
  hal::Endpoint drone_;
  std::uint32_t sender_id_;
  link::SenderTable senders_;  // the drone is its one sender
  link::PacketSealer sealer_;
  bool wants_video_ = false;
  std::uint64_t last_send_us_ = 0;
  GroundLinkStats stats_;
  link::TelemetryMessage telemetry_;
  std::array<ReceivedTelemetry, kTelemetryBacklog> backlog_{};  // ring
  std::size_t backlog_start_ = 0, backlog_size_ = 0;
  DroneClock drone_clock_;
  std::vector<link::ParamValueMessage> params_;
  std::vector<link::StatusTextMessage> texts_;
  std::uint32_t heartbeats_ = 0;
  std::uint8_t rx_[link::kMaxPacket + 1];
  std::uint8_t tx_[link::kMaxPacket];
};

}  // namespace swiftlet::ground
