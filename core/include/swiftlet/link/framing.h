// The Swiftlet wire protocol's framing (spec: docs/protocol.md): the header every datagram
// starts with, its checks, and the errors every decoder reports. Little-endian datagrams:
//
//   header (24 B) | payload (payload_length B) | [auth: counter u64, tag 8 B] if flags.signed
//
// The header names the sender (a random id per ground program; 0 for the drone), the direction
// and the drone's boot session, all inside the signed part, so a reflected or replayed datagram
// fails a check instead of moving anyone's anti-replay window.
//
// The payloads are in messages.h (flight and parameters) and video/video_chunk.h (video).
#pragma once

#include <cstddef>
#include <cstdint>

namespace swiftlet::link {

inline constexpr std::uint16_t kMagic = 0x5753;  // bytes 'S' 'W'
// 5: boot-only parameters, wake source and sample age; 4: specific force; 3: sender, session,
// direction; 2: height
inline constexpr std::uint8_t kVersion = 6;
inline constexpr std::size_t kHeaderSize = 24;
inline constexpr std::size_t kAuthSize = 16;  // 64-bit counter + 8-byte truncated HMAC
inline constexpr std::size_t kTagSize = 8;
inline constexpr std::size_t kMaxPacket = 1200;  // a 1000-byte video chunk plus framing fits
inline constexpr std::size_t kMaxTelemetryPacket = 256;
// The longest status text (StatusTextMessage), also what the drone's parts fill in for one.
inline constexpr std::size_t kMaxStatusText = 96;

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

// Frames a payload under `h` (type, flags, sequence, timestamp, sender, session; the length is
// payload_size), leaving room for the auth block when h is signed (sign() fills it). Returns
// the datagram size so far (header + payload), 0 when it does not fit.
std::size_t frame(const Header& h, const std::uint8_t* payload, std::size_t payload_size,
                  std::uint8_t* out, std::size_t capacity);

}  // namespace swiftlet::link
