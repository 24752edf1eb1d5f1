#include "swiftlet/ground/arm_request.h"

namespace swiftlet::ground {

std::optional<ArmOutcome> ArmRequest::request(bool arm, std::uint64_t now_us) {
  std::optional<ArmOutcome> superseded;
  if (pending_)
    superseded = ArmOutcome{false, pending_->arming, "superseded by another arm or disarm request"};
  switch_ = arm;
  if (arm) armed_seen_ = false;
  pending_ = Pending{arm, now_us};
  return superseded;
}

std::optional<ArmOutcome> ArmRequest::cancel(const std::string& why) {
  switch_ = false;
  armed_seen_ = false;
  if (!pending_) return std::nullopt;
  ArmOutcome o{false, pending_->arming, why};
  pending_.reset();
  return o;
}

std::optional<ArmOutcome> ArmRequest::update(const FlightTelemetry& f, std::uint64_t now_us) {
  std::optional<ArmOutcome> out;
  if (pending_) {
    const std::uint64_t age = now_us > pending_->start_us ? now_us - pending_->start_us : 0;
    if (pending_->arming) {
      if (f.state == FlightState::kArmed) {
        out = ArmOutcome{true, true, "ARMED"};
      } else if (age > kRefusalSettleUs && f.state == FlightState::kDisarmed &&
                 f.arm_refusal != ArmRefusal::kNone) {
        switch_ = false;
        out = ArmOutcome{false, true, std::string("arming refused: ") + to_string(f.arm_refusal)};
      } else if (age > kAnswerUs) {
        switch_ = false;
        out = ArmOutcome{false, true, "the drone did not arm (arming needs " + hint_ + ")"};
      }
    } else if (f.state == FlightState::kDisarmed) {
      out = ArmOutcome{true, false, "DISARMED"};
    } else if (age > kAnswerUs) {
      out = ArmOutcome{false, false,
                       std::string("still ") + to_string(f.state) + " (disarming needs " + hint_ +
                           ", or a kill)"};
    }
    if (out) pending_.reset();
  }
  // The drone disarmed by itself: the switch goes off too, so that arming again is a
  // deliberate request (and the drone's "release arm first" does not refuse it).
  if (f.state != FlightState::kDisarmed) armed_seen_ = true;
  if (armed_seen_ && f.state == FlightState::kDisarmed && !pending_arm()) {
    switch_ = false;
    armed_seen_ = false;
  }
  return out;
}

}  // namespace swiftlet::ground
