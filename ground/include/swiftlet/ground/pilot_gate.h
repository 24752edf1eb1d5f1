// PilotGate: decides what the ground station sends the drone from what its browser pages ask.
//
// - One page flies at a time (the "pilot"): a page that sends input with its deadman held while
//   the pilot's is not (or there is none) becomes the pilot. Other pages' sticks, arm and disarm
//   are ignored (counted); kill is taken from any page.
// - Deadman held (gamepad connected or a key held, as the page reports it) and input fresh:
//   the pilot's command is sent as it is.
// - Deadman released with arm off: a disarmed, throttle-zero command is sent (disarming is
//   always allowed).
// - Deadman released with arm on, input older than `stale_us`, or the pilot's page gone:
//   nothing is sent, so the drone's own failsafe (level, hold, descend, disarm) takes over.
//   The ground station never flies on its own.
// - Kill: kill is sent for `kill_hold_us`, whatever else happens.
// Commands leave at the caller's fixed rate (50 Hz), whatever rate the pages send at.
#pragma once

#include <cstdint>
#include <optional>

#include "swiftlet/link/messages.h"

namespace swiftlet::ground {

using ClientId = std::uint64_t;
inline constexpr ClientId kNoClient = 0;

struct PilotInput {
  float throttle = 0.0f;                        // [0, 1]
  float roll = 0.0f, pitch = 0.0f, yaw = 0.0f;  // [-1, 1]
  FlightMode mode = FlightMode::kAngle;
  bool arm = false;
  bool deadman = false;
};

struct PilotGateSettings {
  std::uint64_t stale_us = 250'000;  // input older than this is not flown (page frozen or gone)
  std::uint64_t kill_hold_us = 500'000;
};

enum class InputResult : std::uint8_t { kAccepted, kNotPilot, kBadValue };

struct PilotGateStats {
  std::uint64_t accepted = 0, not_pilot = 0, bad_value = 0, kills = 0;
  std::uint64_t sent = 0, withheld = 0;  // command() calls that sent / sent nothing
};

class PilotGate {
 public:
  explicit PilotGate(PilotGateSettings s = {}) : s_(s) {}

  // Values outside their ranges or not finite are refused (kBadValue), not clamped: a page
  // that sends them is broken and should not fly.
  InputResult on_input(ClientId client, const PilotInput& in, std::uint64_t now_us);
  void on_kill(ClientId client, std::uint64_t now_us);
  void on_disconnect(ClientId client);

  // The command to send now, or nothing.
  std::optional<link::CommandMessage> command(std::uint64_t now_us);

  ClientId pilot() const { return pilot_; }
  // When the pilot's input now in force arrived (0: none yet).
  std::uint64_t input_us() const { return input_us_; }
  // The pilot is flying: deadman held and input fresh.
  bool live(std::uint64_t now_us) const;
  const PilotGateStats& stats() const { return stats_; }

 private:
  PilotGateSettings s_;
  ClientId pilot_ = kNoClient;
  PilotInput input_;
  std::uint64_t input_us_ = 0;
  std::uint64_t kill_until_us_ = 0;
  PilotGateStats stats_;
};

}  // namespace swiftlet::ground
