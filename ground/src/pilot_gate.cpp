#include "swiftlet/ground/pilot_gate.h"

#include <cmath>

namespace swiftlet::ground {

namespace {
bool in_range(float v, float lo, float hi) { return std::isfinite(v) && v >= lo && v <= hi; }
bool valid(const PilotInput& in) {
  return in_range(in.throttle, 0.0f, 1.0f) && in_range(in.roll, -1.0f, 1.0f) &&
         in_range(in.pitch, -1.0f, 1.0f) && in_range(in.yaw, -1.0f, 1.0f) &&
         (in.mode == FlightMode::kAngle || in.mode == FlightMode::kRate);
}
}  // namespace

bool PilotGate::live(std::uint64_t now_us) const {
  return pilot_ != kNoClient && input_.deadman && now_us - input_us_ <= s_.stale_us;
}

InputResult PilotGate::on_input(ClientId client, const PilotInput& in, std::uint64_t now_us) {
  if (!valid(in)) {
    ++stats_.bad_value;
    return InputResult::kBadValue;
  }
  if (client != pilot_) {
    // Only a page holding its deadman takes the controls, and only from a pilot not holding
    // its own: an open page nobody is using cannot disarm the drone by sending "arm off".
    if (!in.deadman || live(now_us)) {
      ++stats_.not_pilot;
      return InputResult::kNotPilot;
    }
    pilot_ = client;
  }
  input_ = in;
  input_us_ = now_us;
  ++stats_.accepted;
  return InputResult::kAccepted;
}

void PilotGate::on_kill(ClientId, std::uint64_t now_us) {
  kill_until_us_ = now_us + s_.kill_hold_us;
  ++stats_.kills;
}

void PilotGate::on_disconnect(ClientId client) {
  if (client == pilot_) pilot_ = kNoClient;
}

std::optional<link::CommandMessage> PilotGate::command(std::uint64_t now_us) {
  link::CommandMessage c;
  if (now_us < kill_until_us_) {
    c.kill = true;
    ++stats_.sent;
    return c;
  }
  const bool fresh = pilot_ != kNoClient && now_us - input_us_ <= s_.stale_us;
  if (fresh && input_.deadman) {
    c.throttle = input_.throttle;
    c.roll = input_.roll;
    c.pitch = input_.pitch;
    c.yaw = input_.yaw;
    c.mode = input_.mode;
    c.arm = input_.arm;
    ++stats_.sent;
    return c;
  }
  if (fresh && !input_.arm) {  // disarmed (or disarming) without the deadman: safe to send
    c.mode = input_.mode;
    ++stats_.sent;
    return c;
  }
  ++stats_.withheld;
  return std::nullopt;
}

}  // namespace swiftlet::ground
