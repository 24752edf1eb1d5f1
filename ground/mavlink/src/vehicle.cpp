#include "swiftlet/mavlink/vehicle.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "swiftlet/math/euler.h"
#include "swiftlet/mavlink/param_names.h"

namespace swiftlet::mavlink {

namespace {

constexpr float kDegToRad = 3.14159265358979323846f / 180.0f;
constexpr std::uint64_t kTelemetryFreshUs = 1'000'000;  // older: the drone is not heard
constexpr std::uint64_t kRetryWindowUs = 3'000'000;     // a retry within this gets the same answer
constexpr std::uint64_t kParamSetAnswerUs = 2'000'000;
constexpr std::uint64_t kParamTableRetryUs = 3'000'000;
constexpr std::uint64_t kRefusalTextEveryUs = 2'000'000;
constexpr std::size_t kAnswersKept = 16;
constexpr std::size_t kListingsKept = 8;

// MAV_MODE_FLAG, MAV_STATE, MAV_SYS_STATUS_SENSOR (common.xml, minimal.xml).
constexpr std::uint8_t kModeCustom = 1, kModeStabilize = 16, kModeManual = 64, kModeArmed = 128;
constexpr std::uint8_t kStateBoot = 1, kStateStandby = 3, kStateActive = 4, kStateCritical = 5;
constexpr std::uint32_t kSensorGyro = 1, kSensorAccel = 2, kSensorRateControl = 1024,
                        kSensorAttitude = 2048, kSensorMotors = 32768, kSensorAhrs = 2097152,
                        kSensorBattery = 33554432, kSensorPrearm = 268435456;
constexpr std::uint64_t kCapCommandInt = 8, kCapMavlink2 = 8192, kCapParamCCast = 131072;

std::uint32_t boot_ms(const link::TelemetryMessage& t) {
  return static_cast<std::uint32_t>(t.flight.timestamp_us / 1000);
}

std::uint8_t system_status(const FlightTelemetry& f) {
  if (!f.imu_healthy || f.state == FlightState::kFailsafe) return kStateCritical;
  if (f.state == FlightState::kArmed) return kStateActive;
  if (!f.estimator_ready) return kStateBoot;
  return kStateStandby;
}

std::uint32_t parse_version(const std::string& v) {
  unsigned major = 0, minor = 0, patch = 0;
  if (std::sscanf(v.c_str(), "%u.%u.%u", &major, &minor, &patch) != 3) return 0;
  // flight_sw_version: major, minor, patch, FIRMWARE_VERSION_TYPE (255 official) in bytes 3..0.
  return (major & 0xFF) << 24 | (minor & 0xFF) << 16 | (patch & 0xFF) << 8 | 0xFF;
}

std::int16_t valid_axis(std::int16_t v) { return v == ManualControl::kInvalid ? 0 : v; }

}  // namespace

MavlinkVehicle::MavlinkVehicle(ground::Hub& hub, VehicleSettings s, Send send, UnixClock unix_clock)
    : hub_(hub),
      s_(std::move(s)),
      send_(std::move(send)),
      unix_clock_(std::move(unix_clock)),
      signing_(s_.key ? std::optional<Signing>(std::in_place, *s_.key, s_.link_id, s_.signed_only)
                      : std::nullopt),
      parser_(signing_ ? &*signing_ : nullptr),
      encoder_(s_.sysid, kCompAutopilot1, signing_ ? &*signing_ : nullptr),
      source_(hub.open_source(ground::SourceKind::kMavlink)) {
  for (const hal::Endpoint& t : s_.targets) peers_.push_back({t, 0, true});
  // Default intervals: QGC's HUD wants attitude at 10-50 Hz; the rest at the rates PX4 and
  // ArduPilot use for a telemetry radio. Telemetry arrives at 50 Hz, the fastest any can go.
  streams_ = {{Heartbeat::kId, 1'000'000, 1'000'000},
              {SysStatus::kId, 500'000, 500'000},
              {SystemTime::kId, 1'000'000, 1'000'000},
              {Attitude::kId, 40'000, 40'000},
              {AttitudeQuaternion::kId, 100'000, 100'000},
              {HighresImu::kId, 100'000, 100'000},
              {BatteryStatus::kId, 1'000'000, 1'000'000},
              {VfrHud::kId, 250'000, 250'000},
              {Altitude::kId, 250'000, 250'000}};
  hub_.add_listener(this);
}

MavlinkVehicle::~MavlinkVehicle() {
  hub_.remove_listener(this);
  hub_.close_source(source_);
}

std::int64_t MavlinkVehicle::interval_us(std::uint32_t msgid) const {
  for (const Stream& st : streams_) {
    if (st.msgid == msgid) return st.interval_us;
  }
  return -1;
}

MavlinkVehicle::Stream* MavlinkVehicle::stream(std::uint32_t msgid) {
  for (Stream& st : streams_) {
    if (st.msgid == msgid) return &st;
  }
  return nullptr;
}

template <class M>
void MavlinkVehicle::send_to(const hal::Endpoint& to, const M& m) {
  std::uint8_t buf[kMaxFrame];
  const std::size_t n = encoder_.encode(m, buf, unix_clock_());
  send_(to, buf, n);
  ++stats_.sent;
  stats_.send_bytes += n;
}

template <class M>
void MavlinkVehicle::broadcast(const M& m) {
  // One encoding (one sequence number) to every peer, as a radio broadcast would be.
  std::uint8_t buf[kMaxFrame];
  const std::size_t n = encoder_.encode(m, buf, unix_clock_());
  for (const Peer& p : peers_) {
    send_(p.at, buf, n);
    ++stats_.sent;
    stats_.send_bytes += n;
  }
}

void MavlinkVehicle::note_peer(const hal::Endpoint& from) {
  const std::uint64_t now = hub_.now();
  for (Peer& p : peers_) {
    if (p.at == from) {
      p.heard_us = now;
      return;
    }
  }
  std::erase_if(peers_,
                [&](const Peer& p) { return !p.fixed && now - p.heard_us > s_.peer_timeout_us; });
  if (peers_.size() >= s_.max_peers) {
    ++stats_.peers_refused;
    return;
  }
  peers_.push_back({from, now, false});
  stats_.peers = peers_.size();
}

void MavlinkVehicle::on_datagram(const hal::Endpoint& from, const std::uint8_t* data,
                                 std::size_t size) {
  parser_.parse(data, size, unix_clock_(), [&](const Frame& f) { handle(from, f); });
  stats_.parser = parser_.stats();
}

void MavlinkVehicle::handle(const hal::Endpoint& from, const Frame& f) {
  note_peer(from);
  auto for_us = [&](std::uint8_t system, std::uint8_t component) {
    const bool ok =
        (system == 0 || system == s_.sysid) && (component == 0 || component == kCompAutopilot1);
    if (!ok) ++stats_.not_for_us;
    return ok;
  };
  switch (f.msgid) {
    case Heartbeat::kId:
      if (f.as<Heartbeat>().type == kMavTypeGcs) ++stats_.gcs_heartbeats;
      return;
    case ManualControl::kId: {
      const auto m = f.as<ManualControl>();
      if (m.target != s_.sysid) {
        ++stats_.not_for_us;
        return;
      }
      return on_manual_control(from, m);
    }
    case CommandLong::kId: {
      const auto m = f.as<CommandLong>();
      if (!for_us(m.target_system, m.target_component)) return;
      return handle_command(from,
                            {m.command,
                             {m.param1, m.param2, m.param3, m.param4, m.param5, m.param6, m.param7},
                             m.confirmation,
                             f.sysid,
                             f.compid});
    }
    case CommandInt::kId: {
      const auto m = f.as<CommandInt>();
      if (!for_us(m.target_system, m.target_component)) return;
      return handle_command(from, {m.command,
                                   {m.param1, m.param2, m.param3, m.param4, static_cast<float>(m.x),
                                    static_cast<float>(m.y), m.z},
                                   0,
                                   f.sysid,
                                   f.compid});
    }
    case ParamRequestList::kId: {
      const auto m = f.as<ParamRequestList>();
      if (!for_us(m.target_system, m.target_component)) return;
      if (!params_complete() && hub_.list_params()) params_requested_us_ = hub_.now();
      std::erase_if(listings_, [&](const Listing& l) { return l.to == from; });  // a restart
      if (listings_.size() >= kListingsKept) listings_.erase(listings_.begin());
      listings_.push_back({from, 0, hub_.now()});
      return;
    }
    case ParamRequestRead::kId: {
      const auto m = f.as<ParamRequestRead>();
      if (!for_us(m.target_system, m.target_component)) return;
      std::size_t index = 0;
      if (m.param_index >= 0) {
        index = static_cast<std::size_t>(m.param_index);
        if (index >= params_.size() || !params_[index].known) {
          ++stats_.param_unknown;
          return;
        }
      } else if (find_param(to_string(m.param_id), &index) == nullptr) {
        ++stats_.param_unknown;
        return;
      }
      return send_param(&from, index);
    }
    case ParamSet::kId: {
      const auto m = f.as<ParamSet>();
      if (!for_us(m.target_system, m.target_component)) return;
      const std::string id = to_string(m.param_id);
      std::size_t index = 0;
      const CachedParam* p = find_param(id, &index);
      if (p == nullptr) {
        ++stats_.param_unknown;
        return text_to(&from, 4, "PARAM_SET: no parameter " + id);
      }
      ++stats_.param_sets;
      if (!hub_.set_param(p->name, m.param_value))
        return text_to(&from, 4, "PARAM_SET: the drone has not answered yet");
      pending_sets_[p->name] = {from, hub_.now()};
      return;
    }
    case MissionRequestList::kId: {
      const auto m = f.as<MissionRequestList>();
      if (!for_us(m.target_system, m.target_component)) return;
      MissionCount c;  // no missions, fences or rally points: Swiftlet flies by hand
      c.count = 0;
      c.target_system = f.sysid;
      c.target_component = f.compid;
      c.mission_type = m.mission_type;
      return send_to(from, c);
    }
    default:
      ++stats_.ignored;  // a message we know but a vehicle answers nothing to (our own kinds, acks)
      return;
  }
}

void MavlinkVehicle::on_manual_control(const hal::Endpoint& from, const ManualControl& m) {
  // MANUAL_CONTROL (manual_control.md): x forward = pitch forward (nose down), y right = roll
  // right, z thrust (0..1000; negative thrust is not flown), r = yaw clockwise; each +-1000.
  ground::PilotInput in;
  in.pitch = -std::clamp(valid_axis(m.x) / 1000.0f, -1.0f, 1.0f);
  in.roll = std::clamp(valid_axis(m.y) / 1000.0f, -1.0f, 1.0f);
  in.throttle = std::clamp(valid_axis(m.z) / 1000.0f, 0.0f, 1.0f);
  in.yaw = std::clamp(valid_axis(m.r) / 1000.0f, -1.0f, 1.0f);
  in.mode = FlightMode::kAngle;
  in.deadman = true;  // a ground station sends MANUAL_CONTROL only while its joystick is active
  in.arm = arm_.on();
  switch (hub_.pilot_input(source_, in)) {
    case ground::InputResult::kAccepted:
      ++stats_.manual_accepted;
      break;
    case ground::InputResult::kBadValue:
      ++stats_.manual_refused;
      break;
    case ground::InputResult::kNotPilot:
      ++stats_.manual_not_pilot;
      if (hub_.now() >= next_refusal_text_us_) {
        next_refusal_text_us_ = hub_.now() + kRefusalTextEveryUs;
        text_to(&from, 4,
                std::string(ground::to_string(hub_.kind_of(hub_.pilot()))) +
                    " is flying: MAVLink's sticks are refused until it lets go");
      }
      break;
  }
}

void MavlinkVehicle::ack(const hal::Endpoint& to, const Command& c, Result r) {
  CommandAck a;
  a.command = c.id;
  a.result = static_cast<std::uint8_t>(r);
  a.target_system = c.sysid;
  a.target_component = c.compid;
  send_to(to, a);
  if (r == Result::kInProgress) return;
  const CommandKey key{to, c.sysid, c.compid, c.id};
  std::erase_if(answered_, [&](const Answered& e) { return e.key == key; });
  if (answered_.size() >= kAnswersKept) answered_.erase(answered_.begin());
  answered_.push_back({key, r, hub_.now()});
}

void MavlinkVehicle::text_to(const hal::Endpoint* to, std::uint8_t severity,
                             const std::string& text) {
  // STATUSTEXT carries 50 characters; a longer text goes in chunks sharing a non-zero id, the
  // last one NUL-terminated (an empty chunk when the text fills its chunks exactly).
  StatusText t;
  t.severity = severity;
  if (text.size() <= t.text.size()) {
    set_text(t.text, text);
    if (to != nullptr)
      send_to(*to, t);
    else
      broadcast(t);
    return;
  }
  if (++text_id_ == 0) text_id_ = 1;
  t.id = text_id_;
  for (std::size_t at = 0, seq = 0; at <= text.size(); at += t.text.size(), ++seq) {
    set_text(t.text, text.substr(at, t.text.size()));
    t.chunk_seq = static_cast<std::uint8_t>(seq);
    if (to != nullptr)
      send_to(*to, t);
    else
      broadcast(t);
    if (text.size() - at < t.text.size()) break;  // this chunk had the NUL
  }
}

void MavlinkVehicle::handle_command(const hal::Endpoint& from, const Command& c) {
  ++stats_.commands;
  const CommandKey key{from, c.sysid, c.compid, c.id};
  // A retry (COMMAND_LONG's confirmation counts them) of a command still being carried out, or
  // answered a moment ago: the same answer, not the action again (command.md).
  if (arm_waiting_ && arm_waiting_->second.id == c.id && arm_waiting_->first == from &&
      c.confirmation > 0) {
    ++stats_.command_retries;
    return ack(from, c, Result::kInProgress);
  }
  if (c.confirmation > 0) {
    for (const Answered& a : answered_) {
      if (a.key == key && hub_.now() - a.at_us < kRetryWindowUs) {
        ++stats_.command_retries;
        return ack(from, c, a.result);
      }
    }
  }
  switch (c.id) {
    case kCmdComponentArmDisarm:
      if (c.p[0] == 1.0f) return start_arm(from, c);
      if (c.p[0] == 0.0f) return start_disarm(from, c);
      return ack(from, c, Result::kDenied);
    case kCmdRequestMessage: {
      const auto id = static_cast<std::uint32_t>(c.p[0]);
      if (!(c.p[0] >= 0.0f) ||
          (interval_us(id) < 0 && id != AutopilotVersion::kId && id != ProtocolVersion::kId)) {
        return ack(from, c, Result::kDenied);
      }
      if (id != AutopilotVersion::kId && id != ProtocolVersion::kId && !last_) {
        return ack(from, c, Result::kTemporarilyRejected);  // no telemetry to fill it from yet
      }
      ack(from, c, Result::kAccepted);  // the ACK first, then the message (command.md)
      send_message_now(&from, id);
      return;
    }
    case kCmdRequestAutopilotCapabilities:
      ack(from, c, Result::kAccepted);
      send_message_now(&from, AutopilotVersion::kId);
      return;
    case kCmdRequestProtocolVersion:
      ack(from, c, Result::kAccepted);
      send_message_now(&from, ProtocolVersion::kId);
      return;
    case kCmdSetMessageInterval: {
      Stream* st = stream(static_cast<std::uint32_t>(c.p[0]));
      if (st == nullptr || !(c.p[1] >= -1.0f)) return ack(from, c, Result::kDenied);
      const auto us = static_cast<std::int64_t>(c.p[1]);
      st->interval_us = us == -1 ? 0 : us == 0 ? st->default_us : us;
      st->next_us = 0;
      return ack(from, c, Result::kAccepted);
    }
    case kCmdGetMessageInterval: {
      const auto id = static_cast<std::uint32_t>(c.p[0]);
      const std::int64_t us = interval_us(id);
      if (us < 0) return ack(from, c, Result::kDenied);
      ack(from, c, Result::kAccepted);
      MessageInterval mi;
      mi.message_id = static_cast<std::uint16_t>(id);
      mi.interval_us = us == 0 ? -1 : static_cast<std::int32_t>(us);
      send_to(from, mi);
      return;
    }
    default:
      ++stats_.commands_unsupported;
      return ack(from, c, Result::kUnsupported);
  }
}

void MavlinkVehicle::start_arm(const hal::Endpoint& from, const Command& c) {
  if (!hub_.connected_to_drone()) {
    text_to(&from, 4, "arming: the drone has not answered yet");
    return ack(from, c, Result::kTemporarilyRejected);
  }
  const ground::SourceId pilot = hub_.pilot();
  if (pilot != source_ || !hub_.pilot_live()) {
    const bool other = pilot != ground::kNoClient && pilot != source_ && hub_.pilot_live();
    text_to(&from, 4,
            other ? std::string("arming: ") + ground::to_string(hub_.kind_of(pilot)) +
                        " is flying; MAVLink is refused until it lets go"
                  : "arming: send MANUAL_CONTROL (enable the joystick) first; the drone flies only "
                    "on live sticks");
    return ack(from, c, Result::kDenied);
  }
  if (arm_waiting_) ack(arm_waiting_->first, arm_waiting_->second, Result::kCancelled);
  arm_.request(true, hub_.now());
  arm_waiting_ = {from, c};
}

void MavlinkVehicle::start_disarm(const hal::Endpoint& from, const Command& c) {
  if (c.p[1] == kForceDisarmMagic) {
    // Forced disarm: the kill switch, from any source, whoever is flying.
    hub_.kill(source_);
    if (arm_waiting_) ack(arm_waiting_->first, arm_waiting_->second, Result::kFailed);
    arm_waiting_.reset();
    arm_.cancel("kill");
    text_to(&from, 2, "kill: motors stopped");
    return ack(from, c, Result::kAccepted);
  }
  if (last_ && last_->flight.state == FlightState::kDisarmed) {
    arm_.cancel("disarmed");
    return ack(from, c, Result::kAccepted);
  }
  if (hub_.pilot() != source_) {
    text_to(&from, 4,
            std::string("disarm: ") + ground::to_string(hub_.kind_of(hub_.pilot())) +
                " is flying; force the disarm (kill) to stop the motors");
    return ack(from, c, Result::kDenied);
  }
  if (arm_waiting_) ack(arm_waiting_->first, arm_waiting_->second, Result::kFailed);
  arm_.request(false, hub_.now());
  arm_waiting_ = {from, c};
  // The disarm goes out at once, whether or not the joystick is still sending: deadman
  // released with arm off is always flown as a disarm (pilot_gate.h).
  ground::PilotInput off;
  hub_.pilot_input(source_, off);
}

bool MavlinkVehicle::send_message_now(const hal::Endpoint* to, std::uint32_t msgid) {
  auto out = [&](const auto& m) {
    if (to != nullptr)
      send_to(*to, m);
    else
      broadcast(m);
  };
  if (msgid == AutopilotVersion::kId) {
    AutopilotVersion v;
    v.capabilities = kCapMavlink2 | kCapParamCCast | kCapCommandInt;
    v.flight_sw_version = parse_version(s_.version);
    out(v);
    return true;
  }
  if (msgid == ProtocolVersion::kId) {
    out(ProtocolVersion{});  // 2.0 only: MAVLink 1 is refused
    return true;
  }
  if (!last_) return false;
  const link::TelemetryMessage& t = *last_;
  const FlightTelemetry& f = t.flight;
  const bool armed = f.state != FlightState::kDisarmed;
  const float rate[3] = {f.rate_dps[0] * kDegToRad, f.rate_dps[1] * kDegToRad,
                         f.rate_dps[2] * kDegToRad};
  // The link carries the attitude as a quaternion only (roll_deg & co. are the drone's own).
  const EulerZyx euler = euler_from_quaternion(f.attitude);
  switch (msgid) {
    case Heartbeat::kId: {
      Heartbeat h;
      h.type = kMavTypeQuadrotor;
      h.autopilot = kMavAutopilotGeneric;
      h.base_mode = static_cast<std::uint8_t>(kModeCustom | kModeManual |
                                              (f.mode == FlightMode::kAngle ? kModeStabilize : 0) |
                                              (armed ? kModeArmed : 0));
      h.custom_mode = static_cast<std::uint32_t>(f.mode);
      h.system_status = system_status(f);
      out(h);
      return true;
    }
    case SysStatus::kId: {
      SysStatus st;
      const std::uint32_t always =
          kSensorGyro | kSensorAccel | kSensorAhrs | kSensorBattery | kSensorPrearm;
      const std::uint32_t flying = kSensorRateControl | kSensorAttitude | kSensorMotors;
      st.sensors_present = always | flying;
      st.sensors_enabled = always | (armed ? flying : 0);
      st.sensors_health = flying;
      if (t.port.battery_level != BatteryLevel::kCritical) st.sensors_health |= kSensorBattery;
      if (f.imu_healthy) st.sensors_health |= kSensorGyro | kSensorAccel;
      if (f.estimator_ready) st.sensors_health |= kSensorAhrs;
      if (armed || f.arm_refusal == ArmRefusal::kNone) st.sensors_health |= kSensorPrearm;
      st.voltage_battery =
          static_cast<std::uint16_t>(std::clamp(t.port.battery_v * 1000.0f, 0.0f, 65534.0f));
      // Telemetry lost on the way here over the last second, from the hub's receive rate and
      // the rate the drone sends at (its loop.telemetry_hz), in 0.01 % units.
      std::size_t index = 0;
      const CachedParam* sent_hz = find_param(to_mavlink_name("loop.telemetry_hz"), &index);
      if (sent_hz != nullptr && sent_hz->value > 0.0f) {
        const double lost = std::clamp(1.0 - hub_.stats().link_rx_hz / sent_hz->value, 0.0, 1.0);
        st.drop_rate_comm = static_cast<std::uint16_t>(lost * 10000.0);
      }
      st.errors_comm = static_cast<std::uint16_t>(hub_.link().stats().rejected);
      out(st);
      return true;
    }
    case SystemTime::kId: {
      SystemTime st;
      st.time_unix_usec = unix_clock_();
      st.time_boot_ms = boot_ms(t);
      out(st);
      return true;
    }
    case Attitude::kId: {
      // Swiftlet's frames are MAVLink's: FRD body, NED earth.
      Attitude a;
      a.time_boot_ms = boot_ms(t);
      a.roll = euler.roll;
      a.pitch = euler.pitch;
      a.yaw = euler.yaw;
      a.rollspeed = rate[0];
      a.pitchspeed = rate[1];
      a.yawspeed = rate[2];
      out(a);
      return true;
    }
    case AttitudeQuaternion::kId: {
      AttitudeQuaternion q;
      q.time_boot_ms = boot_ms(t);
      q.q1 = f.attitude.w;
      q.q2 = f.attitude.x;
      q.q3 = f.attitude.y;
      q.q4 = f.attitude.z;
      q.rollspeed = rate[0];
      q.pitchspeed = rate[1];
      q.yawspeed = rate[2];
      out(q);
      return true;
    }
    case HighresImu::kId: {
      HighresImu imu;
      imu.time_usec = f.timestamp_us;
      imu.xacc = f.accel_m_s2.x;
      imu.yacc = f.accel_m_s2.y;
      imu.zacc = f.accel_m_s2.z;
      imu.xgyro = rate[0];
      imu.ygyro = rate[1];
      imu.zgyro = rate[2];
      // accelerometer and gyro; no magnetometer, pressure or temperature
      imu.fields_updated = 0x3F;
      out(imu);
      return true;
    }
    case BatteryStatus::kId: {
      BatteryStatus b;
      b.voltages.fill(0xFFFF);  // cells unknown: the pack's voltage in the first, the rest unused
      b.voltages[0] =
          static_cast<std::uint16_t>(std::clamp(t.port.battery_v * 1000.0f, 0.0f, 65534.0f));
      b.battery_function = 1;  // MAV_BATTERY_FUNCTION_ALL
      // MAV_BATTERY_CHARGE_STATE: 0 undefined (no battery sensed), 1 ok, 2 low, 3 critical
      b.charge_state = t.port.battery_cells == 0
                           ? 0
                           : static_cast<std::uint8_t>(1 + static_cast<int>(t.port.battery_level));
      out(b);
      return true;
    }
    case VfrHud::kId: {
      VfrHud h;
      h.alt = t.has_height() ? t.port.height_m : 0.0f;
      float heading = std::fmod(euler.yaw / kDegToRad, 360.0f);
      if (heading < 0.0f) heading += 360.0f;
      // 0..359, to the nearest degree
      h.heading = static_cast<std::int16_t>(std::lround(heading) % 360);
      h.throttle = static_cast<std::uint16_t>(std::clamp(f.throttle, 0.0f, 1.0f) * 100.0f + 0.5f);
      out(h);
      return true;
    }
    case Altitude::kId: {
      if (!t.has_height()) return false;
      const float nan = std::numeric_limits<float>::quiet_NaN();
      Altitude a;
      a.time_usec = f.timestamp_us;
      a.altitude_monotonic = a.altitude_local = a.altitude_relative = t.port.height_m;
      a.altitude_amsl = a.altitude_terrain = a.bottom_clearance = nan;
      out(a);
      return true;
    }
    default:
      return false;
  }
}

void MavlinkVehicle::emit_streams(std::uint64_t now_us) {
  for (Stream& st : streams_) {
    if (st.interval_us <= 0 || now_us < st.next_us) continue;
    // On the interval's grid, but never bursting to catch up after a gap.
    st.next_us =
        (st.next_us != 0 && now_us - st.next_us < static_cast<std::uint64_t>(st.interval_us))
            ? st.next_us + static_cast<std::uint64_t>(st.interval_us)
            : now_us + static_cast<std::uint64_t>(st.interval_us);
    send_message_now(nullptr, st.msgid);
  }
}

void MavlinkVehicle::on_telemetry(const ground::ReceivedTelemetry& r) {
  last_ = r.message;
  last_telemetry_us_ = r.received_us;
  if (const auto o = arm_.update(r.message.flight, hub_.now())) {
    if (arm_waiting_) {
      if (!o->ok) text_to(&arm_waiting_->first, 4, o->text);
      const Result res = o->ok                                     ? Result::kAccepted
                         : o->text.rfind("arming refused", 0) == 0 ? Result::kDenied
                                                                   : Result::kFailed;
      ack(arm_waiting_->first, arm_waiting_->second, res);
      arm_waiting_.reset();
    }
  }
  emit_streams(hub_.now());
}

void MavlinkVehicle::on_status_text(const link::StatusTextMessage& m) {
  text_to(nullptr, m.severity <= 7 ? m.severity : 6, m.text);  // syslog levels are MAV_SEVERITY's
}

bool MavlinkVehicle::params_complete() const {
  return !params_.empty() &&
         std::all_of(params_.begin(), params_.end(), [](const CachedParam& p) { return p.known; });
}

const MavlinkVehicle::CachedParam* MavlinkVehicle::find_param(const std::string& mavlink_name,
                                                              std::size_t* index) const {
  for (std::size_t i = 0; i < params_.size(); ++i) {
    if (params_[i].known &&
        (params_[i].mavlink_name == mavlink_name || params_[i].name == mavlink_name)) {
      *index = i;
      return &params_[i];
    }
  }
  return nullptr;
}

void MavlinkVehicle::send_param(const hal::Endpoint* to, std::size_t index) {
  const CachedParam& p = params_[index];
  ParamValue v;
  set_text(v.param_id, p.mavlink_name);
  // Integers, switches and enums as INT32 with the value as a float (PARAM_ENCODE_C_CAST, as
  // AUTOPILOT_VERSION says): every value in the table is exact in a float.
  v.param_type = p.type == ParamType::kFloat ? kParamTypeReal32 : kParamTypeInt32;
  v.param_value = p.value;
  v.param_count = static_cast<std::uint16_t>(params_.size());
  v.param_index = static_cast<std::uint16_t>(index);
  if (to != nullptr)
    send_to(*to, v);
  else
    broadcast(v);
  ++stats_.params_sent;
}

void MavlinkVehicle::on_param_value(const link::ParamValueMessage& v) {
  if (v.index == 0xFFFF || v.index >= v.count) return;  // an unknown name: nothing to cache
  if (params_.size() != v.count) params_.assign(v.count, CachedParam{});
  CachedParam& p = params_[v.index];
  const bool changed = p.known && p.value != v.value;
  p.name = v.name;
  p.mavlink_name = to_mavlink_name(p.name);
  p.value = v.value;
  p.type = v.type;
  p.known = !p.mavlink_name.empty();
  const auto pending = pending_sets_.find(p.name);
  if (pending != pending_sets_.end()) {
    if (v.result != ParamError::kOk) {
      text_to(&pending->second.to, 4,
              "PARAM_SET " + p.mavlink_name + " refused: " + to_string(v.result));
    }
    pending_sets_.erase(pending);
    send_param(nullptr, v.index);  // the stored value, to everyone (parameter.md)
  } else if (changed) {
    send_param(nullptr, v.index);  // set by another front-end: announced
  }
}

void MavlinkVehicle::tick() {
  const std::uint64_t now = hub_.now();
  // The drone's table, once per drone session (a reboot may have changed it), and again while
  // it is incomplete.
  const bool connected = hub_.connected_to_drone();
  const std::uint32_t sessions = hub_.link().stats().sessions;
  const bool new_session = sessions != sessions_seen_;
  sessions_seen_ = sessions;
  if (connected &&
      (new_session || (!params_complete() && now - params_requested_us_ > kParamTableRetryUs))) {
    if (hub_.list_params()) params_requested_us_ = now;
  }
  // Paced lists: one PARAM_VALUE per period, round-robin over the requesters. A list waits
  // for the table (up to the retry time) rather than send a partial count.
  if (!listings_.empty() && now >= next_param_us_) {
    Listing& l = listings_.front();
    if (params_complete() || now - l.started_us > kParamTableRetryUs) {
      while (l.next < params_.size() && !params_[l.next].known) ++l.next;
      if (l.next < params_.size()) {
        send_param(&l.to, l.next++);
        next_param_us_ = now + s_.param_period_us;
      }
      Listing done = l;
      listings_.erase(listings_.begin());
      if (done.next < params_.size()) listings_.push_back(done);
    }
  }
  // A set the drone did not answer: the stored value again, and why.
  for (auto it = pending_sets_.begin(); it != pending_sets_.end();) {
    if (now - it->second.start_us < kParamSetAnswerUs) {
      ++it;
      continue;
    }
    text_to(&it->second.to, 4,
            "PARAM_SET " + to_mavlink_name(it->first) + ": no answer from the drone");
    std::size_t index = 0;
    if (find_param(to_mavlink_name(it->first), &index) != nullptr)
      send_param(&it->second.to, index);
    it = pending_sets_.erase(it);
  }
  // An arm or disarm the drone's telemetry never answered (it fell silent).
  if (arm_waiting_ && now - last_telemetry_us_ > kTelemetryFreshUs) {
    if (const auto o = arm_.update(last_ ? last_->flight : FlightTelemetry{}, now)) {
      text_to(&arm_waiting_->first, 4, o->text);
      ack(arm_waiting_->first, arm_waiting_->second, o->ok ? Result::kAccepted : Result::kFailed);
      arm_waiting_.reset();
    }
  }
  stats_.peers = peers_.size();
}

}  // namespace swiftlet::mavlink
