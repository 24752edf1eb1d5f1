// The Swiftlet wire protocol, version 3 (spec: docs/protocol.md). Little-endian datagrams:
//
//   header (24 B) | payload (payload_length B) | [auth: counter u64, tag 8 B] if flags.signed
//
// The header names the sender (a random id per ground program; 0 for the drone), the direction
// and the drone's boot session, all inside the signed part, so a reflected or replayed datagram
// fails a check instead of moving anyone's anti-replay window.
//
// Every decoder checks every length and range and returns a typed LinkError; none reads outside
// the datagram. Encoders write into caller buffers and fail (returning 0) rather than overflow.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "swiftlet/flight/flight_telemetry.h"
#include "swiftlet/flight/pilot_command.h"
#include "swiftlet/link/byte_io.h"
#include "swiftlet/params/parameters.h"

namespace swiftlet::link {

inline constexpr std::uint16_t kMagic = 0x5753;  // bytes 'S' 'W'
// 5: boot-only parameters, wake source and sample age; 4: specific force; 3: sender, session,
// direction; 2: height
inline constexpr std::uint8_t kVersion = 5;
inline constexpr std::size_t kHeaderSize = 24;
inline constexpr std::size_t kAuthSize = 16;  // 64-bit counter + 8-byte truncated HMAC
inline constexpr std::size_t kTagSize = 8;
inline constexpr std::size_t kMaxPacket = 1200;  // a 1000-byte video chunk plus framing fits
inline constexpr std::size_t kMaxTelemetryPacket = 256;
inline constexpr std::size_t kMaxNameLength = 24;  // parameter names
inline constexpr std::size_t kMaxStatusText = 96;
inline constexpr std::size_t kMaxParamUnit = 20;          // ParamValue: the unit's text
inline constexpr std::size_t kMaxParamDescription = 160;  // ParamValue: what it does

enum class MessageType : std::uint8_t {
  kCommand = 1,
  kTelemetry = 2,
  kParamGet = 3,
  kParamSet = 4,
  kParamValue = 5,
  kParamList = 6,
  kHeartbeat = 7,
  kStatusText = 8,
  kVideoChunk = 9,  // to the video port; payload codec in swiftlet/video/video_chunk.h
};

inline constexpr std::uint8_t kFlagSigned = 0x01;
inline constexpr std::uint8_t kFlagFromDrone = 0x02;  // direction: set on every drone datagram

inline constexpr std::uint32_t kDroneSender = 0;  // the drone's sender id; ground ids are random

// Which way each message type may travel (docs/protocol.md, Messages).
bool sent_by_drone(MessageType t);
bool sent_by_ground(MessageType t);

enum class LinkError : std::uint8_t {
  kOk = 0,
  kTooShort,  // shorter than a header, or than the header says
  kTooLong,   // longer than the header says, or than kMaxPacket
  kBadMagic,
  kBadVersion,
  kUnknownType,
  kBadFlags,    // unknown flag bits or a non-zero reserved byte
  kBadLength,   // the payload length does not fit the message type
  kOutOfRange,  // a field outside its documented range
  kUnsigned,    // signing required, packet not signed
  kBadSignature,
  kReplayed,  // counter already seen
  kStale,     // counter older than the replay window, or a new sender's older than a minute
  kBufferTooSmall,
  kWrongDirection,  // a drone datagram sent to the drone (or the reverse): a reflection
  kWrongSession,    // authentic, but for another boot of the drone (a replay after a reboot)
};
inline constexpr int kLinkErrorCount = static_cast<int>(LinkError::kWrongSession) + 1;

const char* to_string(LinkError e);

struct Header {
  MessageType type = MessageType::kHeartbeat;
  std::uint8_t flags = 0;
  std::uint16_t payload_length = 0;
  std::uint32_t sequence = 0;      // per sender, wraps
  std::uint32_t timestamp_us = 0;  // sender's monotonic clock, wraps every 71.6 min
  std::uint32_t sender = 0;        // kDroneSender, or the ground program's random id
  // The drone's boot session: its own on drone datagrams; on ground datagrams the session they
  // are meant for (0 until the ground has heard the drone). The drone draws it at boot.
  std::uint32_t session = 0;
  std::uint64_t counter = 0;  // signed datagrams: the anti-replay counter (auth block); else 0
  bool is_signed() const { return (flags & kFlagSigned) != 0; }
  bool from_drone() const { return (flags & kFlagFromDrone) != 0; }
};

// Checks magic, version, type, flags and that the datagram is exactly header + payload (+ auth);
// reads the counter of a signed datagram.
LinkError parse_header(const std::uint8_t* data, std::size_t size, Header& out);

// --- messages ------------------------------------------------------------------------------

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
  // Height above take-off, m, up positive; NaN when the drone has none (an MPU6050 alone gives
  // no height). The simulator reports its model's true height, as a perfect rangefinder would.
  float height_m = std::numeric_limits<float>::quiet_NaN();
};

// Drone -> ground: one complete snapshot (205 bytes on the wire with header and auth).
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
inline constexpr std::size_t kTelemetryPayloadSize = 169;

// Frames a payload under `h` (type, flags, sequence, timestamp, sender, session; the length is
// payload_size), leaving room for the auth block when h is signed (sign() fills it). Returns
// the datagram size so far (header + payload), 0 when it does not fit.
std::size_t frame(const Header& h, const std::uint8_t* payload, std::size_t payload_size,
                  std::uint8_t* out, std::size_t capacity);

}  // namespace swiftlet::link
