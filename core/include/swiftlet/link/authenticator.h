// Packet authentication: HMAC-SHA256 truncated to 8 bytes over header, payload and a 64-bit
// per-sender counter, plus an anti-replay window (a 64-packet sliding bitmap, as IPsec's, RFC
// 4303 §3.4.3). The MAC itself is a narrow interface: the host and the ESP32-S3 both implement
// it with mbedTLS (ports/mbedtls), so the core stays free of crypto libraries.
#pragma once

#include <cstddef>
#include <cstdint>

#include "swiftlet/link/protocol.h"

namespace swiftlet::link {

class MessageAuthenticator {
 public:
  // Writes the first kTagSize bytes of HMAC-SHA256(key, data).
  virtual void tag(const std::uint8_t* data, std::size_t size, std::uint8_t out[kTagSize]) const = 0;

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

// PacketSealer: one sender's outgoing packets -- frame, next sequence number, next counter, tag.
// Counters continue from `counter_start` (see DroneLinkSettings::counter_start).
class PacketSealer {
 public:
  PacketSealer(const MessageAuthenticator& mac, std::uint64_t counter_start)
      : mac_(mac), counter_(counter_start) {}
  // Returns the datagram size, 0 when it does not fit `capacity`.
  std::size_t seal(MessageType type, const std::uint8_t* payload, std::size_t size,
                   std::uint32_t timestamp_us, std::uint8_t* out, std::size_t capacity) {
    const std::size_t framed = frame(type, ++sequence_, timestamp_us, payload, size, true, out, capacity);
    return framed == 0 ? 0 : sign(out, framed, ++counter_, mac_);
  }

 private:
  const MessageAuthenticator& mac_;
  std::uint64_t counter_;
  std::uint32_t sequence_ = 0;
};

// Verifies a parsed datagram: signature (constant-time compare), then the replay window, which
// it updates on success. Unsigned packets give kUnsigned.
LinkError verify(const std::uint8_t* packet, std::size_t size, const Header& header,
                 const MessageAuthenticator& mac, ReplayWindow& window);

// Admits one received datagram, the policy both ends share: parse the header, then verify() a
// signed datagram; an unsigned one passes only when `require_signing` is false.
LinkError admit(const std::uint8_t* packet, std::size_t size, const MessageAuthenticator& mac,
                ReplayWindow& window, bool require_signing, Header& header);

}  // namespace swiftlet::link
