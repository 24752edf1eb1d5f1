// GroundLink: the ground station's side of the link (the `swiftlet link` client; the browser
// ground station will build on it). Sends signed commands, heartbeats and parameter requests to
// one drone; takes in telemetry and parameter values, verifying each and counting rejections.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "swiftlet/hal/udp.h"
#include "swiftlet/link/authenticator.h"
#include "swiftlet/link/protocol.h"

namespace swiftlet::ground {

struct GroundLinkStats {
  std::uint32_t sent = 0, send_failures = 0;
  std::uint32_t received = 0, rejected = 0;
  std::array<std::uint32_t, link::kLinkErrorCount> by_reason{};
  std::uint32_t telemetry = 0;
  std::uint32_t dropped = 0;  // accepted but discarded: the caller had not taken the backlog
};

class GroundLink {
 public:
  // counter_start: as DroneLinkSettings::counter_start (the host uses unix microseconds x 1024,
  // so each new client continues above every earlier one with the same key).
  GroundLink(hal::Udp& udp, const link::MessageAuthenticator& mac, const hal::Endpoint& drone,
             std::uint64_t counter_start);

  bool send_command(const link::CommandMessage& c, std::uint64_t now_us);
  bool send_heartbeat(std::uint64_t now_us);
  // False (and nothing sent) for a name longer than link::kMaxNameLength.
  bool get_param(const char* name, std::uint64_t now_us);
  bool set_param(const char* name, float value, std::uint64_t now_us);
  bool list_params(std::uint64_t now_us);

  // Parameter values and status texts wait here until taken, at most this many of each; a
  // caller that never takes them loses what arrives beyond that, counted in stats().dropped.
  static constexpr std::size_t kMaxBacklog = 1024;

  // Takes in every pending datagram. Returns how many were accepted.
  int poll();

  bool has_telemetry() const { return stats_.telemetry > 0; }
  const link::TelemetryMessage& telemetry() const { return telemetry_; }
  std::vector<link::ParamValueMessage> take_param_values();
  std::vector<link::StatusTextMessage> take_status_texts();
  std::uint32_t heartbeats() const { return heartbeats_; }
  const GroundLinkStats& stats() const { return stats_; }

 private:
  bool send(link::MessageType type, const std::uint8_t* payload, std::size_t size, std::uint64_t now_us);
  void reject(link::LinkError e);

  hal::Udp& udp_;
  const link::MessageAuthenticator& mac_;
  hal::Endpoint drone_;
  link::ReplayWindow window_;
  link::PacketSealer sealer_;
  GroundLinkStats stats_;
  link::TelemetryMessage telemetry_;
  std::vector<link::ParamValueMessage> params_;
  std::vector<link::StatusTextMessage> texts_;
  std::uint32_t heartbeats_ = 0;
  std::uint8_t rx_[link::kMaxPacket + 1];
  std::uint8_t tx_[link::kMaxPacket];
};

}  // namespace swiftlet::ground
