// The Swiftlet wire protocol's messages (spec: docs/protocol.md, Messages): the payloads of
// the flight and parameter datagrams, framed as framing.h says.
//
// Every decoder checks every length and range and returns a typed LinkError; none reads outside
// the payload. Encoders write into caller buffers and fail (returning 0) rather than overflow.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "swiftlet/drivers/battery_level.h"
#include "swiftlet/flight/flight_telemetry.h"
#include "swiftlet/flight/pilot_command.h"
#include "swiftlet/link/framing.h"
#include "swiftlet/params/param_types.h"

namespace swiftlet::link {

inline constexpr std::size_t kMaxNameLength = 24;         // parameter names
inline constexpr std::size_t kMaxParamUnit = 20;          // ParamValue: the unit's text
inline constexpr std::size_t kMaxParamDescription = 160;  // ParamValue: what it does

// Ground -> drone, the pilot's sticks and switches (10 bytes on the wire).
struct CommandMessage {
  float throttle = 0.0f;                        // [0, 1]       u16, 1/65535
  float roll = 0.0f, pitch = 0.0f, yaw = 0.0f;  // [-1, 1] i16, 1/32767
  FlightMode mode = FlightMode::kAngle;         // u8
  bool arm = false;                             // actions u8 bit 0
  bool kill = false;                            //            bit 1
};

inline constexpr std::uint8_t kHeartbeatWantsVideo = 0x01;  // ground: send the video here

struct HeartbeatMessage {
  std::uint8_t role = 0;   // 0 drone, 1 ground station
  std::uint8_t state = 0;  // drone: FlightState; ground: flags (kHeartbeatWantsVideo)
  std::uint32_t uptime_ms = 0;
};

struct StatusTextMessage {
  std::uint8_t severity = 6;  // syslog levels: 0 emergency .. 7 debug
  char text[kMaxStatusText + 1] = {};
};

// Ground -> drone: one parameter by index, or by name when index = 0xFFFF.
struct ParamGetMessage {
  std::uint16_t index = 0xFFFF;
  char name[kMaxNameLength + 1] = {};
};

struct ParamSetMessage {
  char name[kMaxNameLength + 1] = {};
  float value = 0.0f;
};

// Drone -> ground: a parameter's value (the answer to get, set and list), with what the drone's
// own table says about it -- default, range, unit, description -- so a ground program of
// another build never describes a parameter from its own, possibly different, table.
struct ParamValueMessage {
  std::uint16_t index = 0;
  std::uint16_t count = 0;  // parameters in the table
  char name[kMaxNameLength + 1] = {};
  float value = 0.0f;
  ParamType type = ParamType::kFloat;
  ParamError result = ParamError::kOk;  // of the set/get that caused it
  float default_value = 0.0f;
  float min = 0.0f, max = 0.0f;
  char unit[kMaxParamUnit + 1] = {};
  char description[kMaxParamDescription + 1] = {};
  // Boot-only parameters (parameters.h): `value` is the stored one, for the next start;
  // `running` what this run flies with (equal unless a change waits for a restart).
  bool boot_only = false;
  float running = 0.0f;
};

// Link statistics the drone reports about what it received.
struct LinkStats {
  std::uint32_t received = 0;
  std::uint32_t rejected = 0;
  std::uint16_t command_age_ms = 0xFFFF;  // the pilot's newest command; 0xFFFF: no command yet
  bool has_pilot = false;                 // some ground program has sent a command
  std::uint32_t pilot = 0;                // the sender id of the ground program flying it
};

// What the drone's port measures beside the flight core (battery ADC; a height sensor if fitted).
struct PortReadings {
  float battery_v = 0.0f;
  std::uint8_t battery_cells = 0;  // 0: no battery sensed (then the level is kOk); at most 15
  BatteryLevel battery_level = BatteryLevel::kOk;
  // Height above take-off, m, up positive; NaN when the drone has none (an MPU6050 alone gives
  // no height). The simulator reports its model's true height, as a perfect rangefinder would.
  float height_m = std::numeric_limits<float>::quiet_NaN();
};

// The battery's grade as the front ends name it: "none" when no battery is sensed.
inline const char* battery_grade(const PortReadings& p) {
  return p.battery_cells == 0 ? "none" : to_string(p.battery_level);
}

// Drone -> ground: one complete snapshot (210 bytes on the wire with header and auth).
struct TelemetryMessage {
  FlightTelemetry flight;
  PortReadings port;
  LinkStats link;
  bool has_height() const { return port.height_m == port.height_m; }  // not NaN
};

// Copies a parameter name into a message field; false (dst untouched) when it is longer than
// kMaxNameLength, since a truncated name would name another parameter or none.
bool copy_name(char (&dst)[kMaxNameLength + 1], const char* name);

// Payload encoders: return the payload size, 0 if it does not fit.
std::size_t encode(const CommandMessage& m, std::uint8_t* out, std::size_t capacity);
std::size_t encode(const HeartbeatMessage& m, std::uint8_t* out, std::size_t capacity);
std::size_t encode(const StatusTextMessage& m, std::uint8_t* out, std::size_t capacity);
std::size_t encode(const ParamGetMessage& m, std::uint8_t* out, std::size_t capacity);
std::size_t encode(const ParamSetMessage& m, std::uint8_t* out, std::size_t capacity);
std::size_t encode(const ParamValueMessage& m, std::uint8_t* out, std::size_t capacity);
std::size_t encode(const TelemetryMessage& m, std::uint8_t* out, std::size_t capacity);

LinkError decode(const std::uint8_t* payload, std::size_t size, CommandMessage& m);
LinkError decode(const std::uint8_t* payload, std::size_t size, HeartbeatMessage& m);
LinkError decode(const std::uint8_t* payload, std::size_t size, StatusTextMessage& m);
LinkError decode(const std::uint8_t* payload, std::size_t size, ParamGetMessage& m);
LinkError decode(const std::uint8_t* payload, std::size_t size, ParamSetMessage& m);
LinkError decode(const std::uint8_t* payload, std::size_t size, ParamValueMessage& m);
LinkError decode(const std::uint8_t* payload, std::size_t size, TelemetryMessage& m);

inline constexpr std::size_t kCommandPayloadSize = 10;
inline constexpr std::size_t kTelemetryPayloadSize = 170;

}  // namespace swiftlet::link
