// MavlinkVehicle: Swiftlet as a MAVLink 2 vehicle (sysid configurable, MAV_COMP_ID_AUTOPILOT1),
// a front-end of the ground hub (docs/mavlink.md). No sockets here: datagrams come in through
// on_datagram() and leave through the Send callback, so every behaviour is tested in-process.
//
// - Streams from the drone's telemetry, each at its own interval (SET_MESSAGE_INTERVAL,
//   REQUEST_MESSAGE): HEARTBEAT, SYS_STATUS, SYSTEM_TIME, ATTITUDE, ATTITUDE_QUATERNION,
//   HIGHRES_IMU, BATTERY_STATUS, VFR_HUD, ALTITUDE (when the drone knows its height). They are
//   sent as telemetry arrives, so when the drone falls silent the heartbeat stops too and the
//   ground station says so -- the hub never speaks for a drone it does not hear.
// - Commands, each answered with COMMAND_ACK (a retry of one in progress gets IN_PROGRESS, a
//   retry of one answered in the last 3 s gets the same answer again, not a second action):
//   arm, disarm and forced disarm (kill), REQUEST_MESSAGE, SET/GET_MESSAGE_INTERVAL; anything
//   else MAV_RESULT_UNSUPPORTED. Missions: a count of 0 of each type.
// - Parameters: the drone's own table (cached from its answers), listed paced, read by name or
//   index, set through the hub and answered with the value the drone stored (also when refused,
//   then with a STATUSTEXT saying why); changes made by other front-ends are announced too.
// - MANUAL_CONTROL flies through the hub's pilot gate (kMavlink source) with its freshness rule.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "swiftlet/ground/arm_request.h"
#include "swiftlet/ground/hub.h"
#include "swiftlet/hal/udp.h"
#include "swiftlet/mavlink/frame.h"

namespace swiftlet::mavlink {

// MAVLink enum values used here (common.xml / minimal.xml, mavlink/mavlink de1e078).
inline constexpr std::uint8_t kCompAutopilot1 = 1;
inline constexpr std::uint8_t kMavTypeQuadrotor = 2, kMavTypeGcs = 6;
inline constexpr std::uint8_t kMavAutopilotGeneric = 0;
inline constexpr std::uint16_t kCmdComponentArmDisarm = 400, kCmdGetMessageInterval = 510,
                               kCmdSetMessageInterval = 511, kCmdRequestMessage = 512,
                               kCmdRequestProtocolVersion = 519,
                               kCmdRequestAutopilotCapabilities = 520;
inline constexpr float kForceDisarmMagic = 21196.0f;  // MAV_CMD_COMPONENT_ARM_DISARM param2
enum class Result : std::uint8_t {
  kAccepted = 0,
  kTemporarilyRejected = 1,
  kDenied = 2,
  kUnsupported = 3,
  kFailed = 4,
  kInProgress = 5,
  kCancelled = 6
};
inline constexpr std::uint8_t kParamTypeInt32 = 6, kParamTypeReal32 = 9;

struct VehicleSettings {
  std::uint8_t sysid = 1;
  std::vector<hal::Endpoint> targets{{0x7f000001, 14550}};  // always sent to: QGC's usual port
  std::optional<SigningKey> key;  // signing on (frames we send are signed)
  bool signed_only = false;       // with a key: drop anything unsigned
  std::uint8_t link_id = 0;
  std::uint64_t param_period_us = 5'000;       // PARAM_VALUE pacing while listing: 200/s
  std::uint64_t peer_timeout_us = 10'000'000;  // a learned peer silent this long is dropped
  std::size_t max_peers = 8;
  std::string version;  // AUTOPILOT_VERSION's flight_sw_version, "major.minor.patch" (empty: 0)
};

struct VehicleStats {
  ParserStats parser;
  std::uint64_t sent = 0, send_bytes = 0;
  std::uint64_t not_for_us = 0;  // addressed to another system or component
  std::uint64_t ignored = 0;     // known messages a vehicle has nothing to do with
  std::uint64_t gcs_heartbeats = 0;
  std::uint64_t commands = 0, commands_unsupported = 0, command_retries = 0;
  std::uint64_t manual_accepted = 0, manual_not_pilot = 0, manual_refused = 0;
  std::uint64_t params_sent = 0, param_sets = 0, param_unknown = 0;
  std::uint64_t peers_refused = 0;  // a new peer while the table was full
  std::size_t peers = 0;
};

class MavlinkVehicle final : public ground::HubListener {
 public:
  using Send =
      std::function<void(const hal::Endpoint& to, const std::uint8_t* data, std::size_t size)>;
  // wall-clock microseconds (SYSTEM_TIME, signing)
  using UnixClock = std::function<std::uint64_t()>;

  MavlinkVehicle(ground::Hub& hub, VehicleSettings s, Send send, UnixClock unix_clock);
  ~MavlinkVehicle();
  MavlinkVehicle(const MavlinkVehicle&) = delete;
  MavlinkVehicle& operator=(const MavlinkVehicle&) = delete;

  void on_datagram(const hal::Endpoint& from, const std::uint8_t* data, std::size_t size);
  // Paced parameter lists, answers that timed out, the parameter table's refresh. Every few ms.
  void tick();

  void on_telemetry(const ground::ReceivedTelemetry& r) override;
  void on_status_text(const link::StatusTextMessage& m) override;
  void on_param_value(const link::ParamValueMessage& v) override;

  const VehicleStats& stats() const { return stats_; }
  ground::SourceId source() const { return source_; }
  // Current interval of a stream, us (0: off); -1 for a message that is not a stream.
  std::int64_t interval_us(std::uint32_t msgid) const;

 private:
  struct Peer {
    hal::Endpoint at;
    std::uint64_t heard_us = 0;
    bool fixed = false;  // a configured target: never dropped
  };
  struct Stream {
    std::uint32_t msgid;
    std::int64_t default_us;
    std::int64_t interval_us;
    std::uint64_t next_us = 0;
  };
  struct CachedParam {
    std::string name, mavlink_name;
    float value = 0.0f;
    ParamType type = ParamType::kFloat;
    bool known = false;
  };
  struct Listing {
    hal::Endpoint to;
    std::size_t next = 0;
    std::uint64_t started_us = 0;
  };
  struct PendingSet {
    hal::Endpoint to;
    std::uint64_t start_us = 0;
  };
  struct CommandKey {
    hal::Endpoint from;
    std::uint8_t sysid, compid;
    std::uint16_t command;
    bool operator==(const CommandKey&) const = default;
  };
  struct Answered {
    CommandKey key;
    Result result;
    std::uint64_t at_us;
  };
  struct Command {
    std::uint16_t id = 0;
    float p[7] = {};
    std::uint8_t confirmation = 0;
    std::uint8_t sysid = 0, compid = 0;
  };

  template <class M>
  void send_to(const hal::Endpoint& to, const M& m);
  template <class M>
  void broadcast(const M& m);
  void note_peer(const hal::Endpoint& from);
  void handle(const hal::Endpoint& from, const Frame& f);
  void handle_command(const hal::Endpoint& from, const Command& c);
  void ack(const hal::Endpoint& to, const Command& c, Result r);
  void text_to(const hal::Endpoint* to, std::uint8_t severity, const std::string& text);
  void on_manual_control(const hal::Endpoint& from, const ManualControl& m);
  void start_arm(const hal::Endpoint& from, const Command& c);
  void start_disarm(const hal::Endpoint& from, const Command& c);
  bool send_message_now(const hal::Endpoint* to, std::uint32_t msgid);
  void emit_streams(std::uint64_t now_us);  // from last_, each stream that is due
  void send_param(const hal::Endpoint* to, std::size_t index);
  const CachedParam* find_param(const std::string& mavlink_name, std::size_t* index) const;
  bool params_complete() const;
  Stream* stream(std::uint32_t msgid);

  ground::Hub& hub_;
  VehicleSettings s_;
  Send send_;
  UnixClock unix_clock_;
  std::optional<Signing> signing_;
  Parser parser_;
  Encoder encoder_;
  ground::SourceId source_;
  VehicleStats stats_;
  std::vector<Peer> peers_;
  std::vector<Stream> streams_;
  std::optional<link::TelemetryMessage> last_;
  std::uint64_t last_telemetry_us_ = 0;
  std::vector<CachedParam> params_;
  std::uint64_t params_requested_us_ = 0;
  std::uint32_t sessions_seen_ = 0;  // the drone's boots the link has learnt; a new one: ask again
  std::vector<Listing> listings_;
  std::uint64_t next_param_us_ = 0;
  std::map<std::string, PendingSet> pending_sets_;  // by the drone's name; bounded by the table
  ground::ArmRequest arm_{"MANUAL_CONTROL being sent (the joystick)"};
  std::optional<std::pair<hal::Endpoint, Command>> arm_waiting_;  // whose arm/disarm to answer
  std::vector<Answered> answered_;  // the last few answers, for retries
  std::uint64_t next_refusal_text_us_ = 0;
  std::uint16_t text_id_ = 0;
};

}  // namespace swiftlet::mavlink
