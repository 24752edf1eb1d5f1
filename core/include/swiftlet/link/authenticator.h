// Packet authentication: HMAC-SHA256 truncated to 8 bytes over header, payload and a 64-bit
// per-sender counter, plus an anti-replay window (a 64-packet sliding bitmap, as IPsec's, RFC
// 4303 §3.4.3). The MAC itself is a narrow interface: the host and the ESP32-S3 both implement
// it with mbedTLS (ports/mbedtls), so the core stays free of crypto libraries.
#pragma once

#include <cstddef>
#include <cstdint>

#include "swiftlet/link/framing.h"

namespace swiftlet::link {

class MessageAuthenticator {
 public:
  // Writes the first kTagSize bytes of HMAC-SHA256(key, data).
  virtual void tag(const std::uint8_t* data, std::size_t size,
                   std::uint8_t out[kTagSize]) const = 0;

 protected:
  ~MessageAuthenticator() = default;
};

class ReplayWindow {
 public:
  static constexpr std::uint64_t kWidth = 64;
  // Checks a counter without recording it.
  LinkError check(std::uint64_t counter) const;
  // Records a counter that passed check() and authentication.
  void accept(std::uint64_t counter);
  std::uint64_t highest() const { return highest_; }

 private:
  std::uint64_t highest_ = 0;  // 0: nothing seen (senders start counting at 1)
  std::uint64_t seen_ = 0;     // bit i: counter highest - i was accepted
};

// Completes a datagram framed with signed_packet = true: appends counter and tag after the
// payload. `size` is what frame() returned; returns the final size (size + kAuthSize).
std::size_t sign(std::uint8_t* packet, std::size_t size, std::uint64_t counter,
                 const MessageAuthenticator& mac);

// PacketSealer: one sender's outgoing datagrams -- frame under its sender id and direction,
// next sequence number, next counter, tag. Counters continue from `counter_start` (see
// DroneLinkSettings::counter_start).
class PacketSealer {
 public:
  PacketSealer(const MessageAuthenticator& mac, std::uint64_t counter_start, std::uint32_t sender,
               bool from_drone)
      : mac_(mac), counter_(counter_start), sender_(sender), from_drone_(from_drone) {}
  // The drone session the datagrams are for (the drone: its own).
  void set_session(std::uint32_t session) { session_ = session; }
  std::uint32_t session() const { return session_; }
  std::uint32_t last_sequence() const { return sequence_; }  // of the newest datagram sealed
  // Returns the datagram size, 0 when it does not fit `capacity`.
  std::size_t seal(MessageType type, const std::uint8_t* payload, std::size_t size,
                   std::uint32_t timestamp_us, std::uint8_t* out, std::size_t capacity) {
    Header h;
    h.type = type;
    h.flags = static_cast<std::uint8_t>(kFlagSigned | (from_drone_ ? kFlagFromDrone : 0));
    h.sequence = ++sequence_;
    h.timestamp_us = timestamp_us;
    h.sender = sender_;
    h.session = session_;
    const std::size_t framed = frame(h, payload, size, out, capacity);
    return framed == 0 ? 0 : sign(out, framed, ++counter_, mac_);
  }

 private:
  const MessageAuthenticator& mac_;
  std::uint64_t counter_;
  std::uint32_t sender_;
  bool from_drone_;
  std::uint32_t session_ = 0;
  std::uint32_t sequence_ = 0;
};

class SenderTable;

// What a receiver admits: the direction it listens to, whether signing is required, and (the
// drone) its own boot session.
struct AdmissionPolicy {
  bool from_drone = false;  // true on the ground: only drone datagrams
  bool require_signing = true;
  std::uint32_t session = 0;  // non-zero: signed datagrams must name this session
};

// Admits one received datagram, the policy both ends share, cheapest test first: the header;
// the direction flag and the type against that direction (a reflection costs no HMAC); an
// unsigned datagram passes only when signing is off; the counter against the sender's window (or
// the freshness bound for a new sender); the tag (constant-time); then the session. Nothing
// changes: the caller decodes the payload and only then records the counter with
// SenderTable::accept, so a datagram that fails anywhere moves no window.
LinkError admit(const std::uint8_t* packet, std::size_t size, const MessageAuthenticator& mac,
                const SenderTable& senders, const AdmissionPolicy& policy, Header& header);

}  // namespace swiftlet::link
