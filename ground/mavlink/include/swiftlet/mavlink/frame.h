// MAVLink 2 framing: the parser for what arrives (one datagram may carry several frames) and
// the encoder for what leaves, with optional message signing.
//
// Wire format (mavlink-devguide guide/serialization.md): 0xFD, len, incompat_flags,
// compat_flags, seq, sysid, compid, msgid (3 bytes LE), payload (len bytes, trailing zeros
// trimmed but never the first byte), CRC-16/MCRF4XX over everything after 0xFD followed by the
// message's CRC_EXTRA; if incompat_flags has 0x01, 13 signature bytes: link id, a 48-bit
// timestamp (10 us units since 2015-01-01 UTC) and the first 6 bytes of
// SHA-256(key || frame up to and with the timestamp) (guide/message_signing.md).
//
// What is dropped (counted, never fatal): bytes that start no frame, frames cut short, unknown
// incompat flags, bad CRC, message ids the codec does not know (their CRC cannot be checked),
// MAVLink 1 frames (0xFE: no signing, CVE-2020-10283's downgrade path), and with a key: bad
// signatures, replays (timestamp not above the stream's last), new streams more than 60 s behind
// our clock, and in signed-only mode anything unsigned.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "swiftlet/mavlink/codec.h"

namespace swiftlet::mavlink {

inline constexpr std::uint8_t kMagicV2 = 0xFD;
inline constexpr std::uint8_t kMagicV1 = 0xFE;
inline constexpr std::uint8_t kIncompatSigned = 0x01;
inline constexpr std::size_t kHeaderSize = 10;  // with the magic byte
inline constexpr std::size_t kChecksumSize = 2;
inline constexpr std::size_t kSignatureSize = 13;
// 280 bytes: the largest MAVLink 2 frame
inline constexpr std::size_t kMaxFrame = kHeaderSize + kMaxPayload + kChecksumSize + kSignatureSize;

// 10 us units since 2015-01-01 00:00 UTC (1 420 070 400 s after the Unix epoch).
std::uint64_t signing_timestamp(std::uint64_t unix_us);

struct Frame {
  std::uint8_t seq = 0, sysid = 0, compid = 0;
  std::uint32_t msgid = 0;
  std::uint8_t payload_length = 0;                  // as received (maybe trimmed)
  std::array<std::uint8_t, kMaxPayload> payload{};  // zero beyond payload_length
  bool is_signed = false;
  std::uint8_t link_id = 0;
  std::uint64_t timestamp = 0;  // signed frames
  template <class M>
  M as() const {
    return decode_payload<M>(payload.data(), payload_length);
  }
};

struct ParserStats {
  std::uint64_t frames = 0;         // accepted
  std::uint64_t signed_frames = 0;  // accepted with a good signature
  std::uint64_t garbage_bytes = 0;  // bytes skipped looking for a frame
  std::uint64_t truncated = 0;
  std::uint64_t bad_flags = 0;
  std::uint64_t bad_crc = 0;
  std::uint64_t unknown_id = 0;
  std::uint64_t mavlink1 = 0;
  std::uint64_t unsigned_refused = 0;  // signed-only mode
  std::uint64_t bad_signature = 0;
  std::uint64_t replayed = 0;  // timestamp not newer than the stream's last
  std::uint64_t too_old = 0;   // a new stream more than 60 s behind our clock
  std::uint64_t dropped() const {
    return truncated + bad_flags + bad_crc + unknown_id + mavlink1 + unsigned_refused +
           bad_signature + replayed + too_old;
  }
};

using SigningKey = std::array<std::uint8_t, 32>;

// The signing state of one link: the key, our link id and timestamp, and the last timestamp of
// each incoming (sysid, compid, link id) stream -- a fixed table; when full, the stream heard
// least recently is forgotten (a frame of it then counts as a new stream: within 60 s of our
// clock and above nothing -- the price of bounded memory, documented in docs/mavlink.md).
class Signing {
 public:
  static constexpr std::size_t kStreams = 32;
  static constexpr std::uint64_t kNewStreamWindow = 6'000'000;  // 60 s in 10 us units

  Signing(const SigningKey& key, std::uint8_t link_id, bool signed_only)
      : key_(key), link_id_(link_id), signed_only_(signed_only) {}

  bool signed_only() const { return signed_only_; }
  std::uint8_t link_id() const { return link_id_; }
  // Our next timestamp: above the last one sent and every good one received, and not behind
  // the clock.
  std::uint64_t next_timestamp(std::uint64_t unix_us);
  // The 6 signature bytes of frame[0, size) (everything up to and with the timestamp).
  void sign(const std::uint8_t* frame, std::size_t size, std::uint8_t out[6]) const;

  enum class Check : std::uint8_t { kOk, kBadSignature, kReplayed, kTooOld };
  // A signed frame (size with the signature): checks the signature and the stream's timestamp,
  // and on success records it.
  Check accept(const std::uint8_t* frame, std::size_t size, std::uint8_t sysid, std::uint8_t compid,
               std::uint64_t unix_us);

 private:
  struct Stream {
    std::uint8_t sysid = 0, compid = 0, link_id = 0;
    bool used = false;
    std::uint64_t timestamp = 0;
    std::uint64_t heard = 0;  // order of arrival, for eviction
  };
  SigningKey key_;
  std::uint8_t link_id_;
  bool signed_only_;
  std::uint64_t timestamp_ = 0;
  std::uint64_t heard_ = 0;
  std::array<Stream, kStreams> streams_{};
};

// Parses every frame of a datagram; calls on_frame(const Frame&) for each one accepted.
class Parser {
 public:
  explicit Parser(Signing* signing = nullptr) : signing_(signing) {}

  template <class F>
  void parse(const std::uint8_t* data, std::size_t size, std::uint64_t unix_us, F&& on_frame) {
    std::size_t at = 0;
    bool boundary = true;  // at the datagram's start or just after a whole frame
    while (at < size) {
      const std::size_t used = next(data + at, size - at, unix_us, boundary);
      boundary = has_frame_ || whole_;
      if (has_frame_) on_frame(frame_);
      at += used;
    }
  }
  const ParserStats& stats() const { return stats_; }

 private:
  // Reads at most one frame at the start of data (or skips what cannot start one); returns the
  // bytes consumed (at least 1), sets has_frame_, and whole_ when a whole (if refused) frame
  // was consumed. A 0xFE byte is taken for a MAVLink 1 frame only at a boundary; elsewhere it
  // is garbage (random bytes are full of them).
  std::size_t next(const std::uint8_t* data, std::size_t size, std::uint64_t unix_us,
                   bool boundary);

  Signing* signing_;
  ParserStats stats_;
  Frame frame_;
  bool has_frame_ = false;
  bool whole_ = false;
};

// Frames messages from one (sysid, compid), numbering them; signs when given a Signing.
class Encoder {
 public:
  Encoder(std::uint8_t sysid, std::uint8_t compid, Signing* signing = nullptr)
      : sysid_(sysid), compid_(compid), signing_(signing) {}

  template <class M>
  std::size_t encode(const M& m, std::uint8_t (&out)[kMaxFrame], std::uint64_t unix_us) {
    std::uint8_t payload[kMaxPayload] = {};
    const std::size_t n = encode_payload(m, payload);
    return frame(M::kId, M::kCrcExtra, payload, n, out, unix_us);
  }
  std::uint8_t sysid() const { return sysid_; }
  std::uint8_t compid() const { return compid_; }

 private:
  std::size_t frame(std::uint32_t msgid, std::uint8_t crc_extra, const std::uint8_t* payload,
                    std::size_t size, std::uint8_t (&out)[kMaxFrame], std::uint64_t unix_us);
  std::uint8_t sysid_, compid_;
  std::uint8_t seq_ = 0;
  Signing* signing_;
};

}  // namespace swiftlet::mavlink
