// ArmRequest: arming and disarming for a front-end whose user asks once -- a ROS service call,
// a MAVLink COMMAND_LONG -- rather than holding a switch as the page's pilot does.
//
// The drone arms like an RC arm switch (pilot_command.h): the command's arm bit must rise while
// every check passes, and the drone refuses to arm again until the bit has been released after a
// refusal, a failsafe or a kill. So the front-end keeps a switch, sends it with its sticks, and
// watches the drone's telemetry for the answer:
// - arm: ARMED within 1.5 s, or the drone's own refusal (believed after 0.5 s, so the refusal
//   left over from before the request is not taken for the answer), or a timeout;
// - disarm: DISARMED within 1.5 s, or a timeout;
// - after a refusal, a timeout, or the drone disarming by itself (landed after a failsafe,
//   killed), the switch goes off, so the next arm is a fresh rising edge.
// One concern, shared by the ROS and MAVLink front-ends.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "swiftlet/flight/flight_telemetry.h"

namespace swiftlet::ground {

struct ArmOutcome {
  bool ok = false;
  bool arming = false;  // the request this answers
  std::string text;     // "ARMED", "arming refused: throttle not low", ...
};

class ArmRequest {
 public:
  static constexpr std::uint64_t kAnswerUs = 1'500'000;
  static constexpr std::uint64_t kRefusalSettleUs = 500'000;

  // input_hint says what the front-end's user must keep doing for the drone to hear it, e.g.
  // "the Joy deadman held" or "MANUAL_CONTROL being sent".
  explicit ArmRequest(std::string input_hint) : hint_(std::move(input_hint)) {}

  // The arm bit to send with this front-end's sticks.
  bool on() const { return switch_; }
  bool pending() const { return pending_.has_value(); }
  bool pending_arm() const { return pending_ && pending_->arming; }

  // A new request; returns the outcome of the one it supersedes, if any was pending.
  std::optional<ArmOutcome> request(bool arm, std::uint64_t now_us);
  // Kill, or the front-end closing: the switch off, a pending request answered with `why`.
  std::optional<ArmOutcome> cancel(const std::string& why);

  // Every telemetry snapshot: the pending request's answer when it is known.
  std::optional<ArmOutcome> update(const FlightTelemetry& f, std::uint64_t now_us);

 private:
  struct Pending {
    bool arming = true;
    std::uint64_t start_us = 0;
  };
  std::string hint_;
  bool switch_ = false;
  bool armed_seen_ = false;  // the drone has been armed since the switch last went on
  std::optional<Pending> pending_;
};

}  // namespace swiftlet::ground
