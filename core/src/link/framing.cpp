#include "swiftlet/link/framing.h"

#include "swiftlet/link/byte_io.h"

namespace swiftlet::link {

const char* to_string(LinkError e) {
  switch (e) {
    case LinkError::kOk:
      return "ok";
    case LinkError::kTooShort:
      return "datagram too short";
    case LinkError::kTooLong:
      return "datagram too long";
    case LinkError::kBadMagic:
      return "bad magic";
    case LinkError::kBadVersion:
      return "unsupported protocol version";
    case LinkError::kUnknownType:
      return "unknown message type";
    case LinkError::kBadFlags:
      return "unknown flags or reserved byte set";
    case LinkError::kBadLength:
      return "payload length does not fit the message";
    case LinkError::kOutOfRange:
      return "field out of range";
    case LinkError::kUnsigned:
      return "unsigned packet where signing is required";
    case LinkError::kBadSignature:
      return "bad signature";
    case LinkError::kReplayed:
      return "replayed packet";
    case LinkError::kStale:
      return "stale packet (older than the replay window)";
    case LinkError::kBufferTooSmall:
      return "output buffer too small";
    case LinkError::kWrongDirection:
      return "wrong direction (a reflected datagram)";
    case LinkError::kWrongSession:
      return "for another boot of the drone (replayed after a reboot?)";
  }
  return "?";
}

bool sent_by_drone(MessageType t) {
  switch (t) {
    case MessageType::kTelemetry:
    case MessageType::kParamValue:
    case MessageType::kHeartbeat:
    case MessageType::kStatusText:
    case MessageType::kVideoChunk:
      return true;
    default:
      return false;
  }
}

bool sent_by_ground(MessageType t) {
  switch (t) {
    case MessageType::kCommand:
    case MessageType::kParamGet:
    case MessageType::kParamSet:
    case MessageType::kParamList:
    case MessageType::kHeartbeat:
      return true;
    default:
      return false;
  }
}

LinkError parse_header(const std::uint8_t* data, std::size_t size, Header& out) {
  if (size < kHeaderSize) return LinkError::kTooShort;
  if (size > kMaxPacket) return LinkError::kTooLong;
  ByteReader r(data, size);
  if (r.u16() != kMagic) return LinkError::kBadMagic;
  if (r.u8() != kVersion) return LinkError::kBadVersion;
  const std::uint8_t type = r.u8();
  if (type < 1 || type > static_cast<std::uint8_t>(MessageType::kVideoChunk))
    return LinkError::kUnknownType;
  const std::uint8_t flags = r.u8();
  const std::uint8_t reserved = r.u8();
  if ((flags & ~(kFlagSigned | kFlagFromDrone)) != 0 || reserved != 0) return LinkError::kBadFlags;
  Header h;
  h.type = static_cast<MessageType>(type);
  h.flags = flags;
  h.payload_length = r.u16();
  h.sequence = r.u32();
  h.timestamp_us = r.u32();
  h.sender = r.u32();
  h.session = r.u32();
  const std::size_t expected = kHeaderSize + h.payload_length + (h.is_signed() ? kAuthSize : 0);
  if (size < expected) return LinkError::kTooShort;
  if (size > expected) return LinkError::kTooLong;
  if (h.is_signed()) {
    ByteReader auth(data + size - kAuthSize, 8);
    h.counter = auth.u64();
  }
  out = h;
  return LinkError::kOk;
}

std::size_t frame(const Header& h, const std::uint8_t* payload, std::size_t payload_size,
                  std::uint8_t* out, std::size_t capacity) {
  const std::size_t total = kHeaderSize + payload_size + (h.is_signed() ? kAuthSize : 0);
  if (payload_size > 0xFFFF || total > capacity || total > kMaxPacket) return 0;
  ByteWriter w(out, capacity);
  w.u16(kMagic);
  w.u8(kVersion);
  w.u8(static_cast<std::uint8_t>(h.type));
  w.u8(h.flags);
  w.u8(0);
  w.u16(static_cast<std::uint16_t>(payload_size));
  w.u32(h.sequence);
  w.u32(h.timestamp_us);
  w.u32(h.sender);
  w.u32(h.session);
  w.bytes(payload, payload_size);
  return w.ok() ? w.size() : 0;
}

}  // namespace swiftlet::link
