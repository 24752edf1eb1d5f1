#include "swiftlet/link/authenticator.h"

namespace swiftlet::link {

LinkError ReplayWindow::check(std::uint64_t counter) const {
  if (counter == 0) return LinkError::kReplayed;  // never a valid counter
  if (counter > highest_) return LinkError::kOk;
  const std::uint64_t age = highest_ - counter;
  if (age >= kWidth) return LinkError::kStale;
  return ((seen_ >> age) & 1u) != 0 ? LinkError::kReplayed : LinkError::kOk;
}

void ReplayWindow::accept(std::uint64_t counter) {
  if (counter > highest_) {
    const std::uint64_t shift = counter - highest_;
    seen_ = shift >= kWidth ? 0 : seen_ << shift;
    seen_ |= 1u;
    highest_ = counter;
  } else {
    seen_ |= std::uint64_t{1} << (highest_ - counter);
  }
}

std::size_t sign(std::uint8_t* packet, std::size_t size, std::uint64_t counter,
                 const MessageAuthenticator& mac) {
  ByteWriter w(packet + size, kAuthSize);
  w.u64(counter);
  mac.tag(packet, size + 8, packet + size + 8);  // header | payload | counter
  return size + kAuthSize;
}

LinkError verify(const std::uint8_t* packet, std::size_t size, const Header& header,
                 const MessageAuthenticator& mac, ReplayWindow& window) {
  if (!header.is_signed()) return LinkError::kUnsigned;
  if (size < kHeaderSize + kAuthSize) return LinkError::kTooShort;
  const std::size_t signed_part = size - kTagSize;
  ByteReader r(packet + size - kAuthSize, 8);
  const std::uint64_t counter = r.u64();
  // Cheap first: a counter the window already refuses costs no HMAC (~18 000 instructions on
  // x86, scripts/count-link-instructions.sh). check() changes nothing, so a forged counter
  // gains an attacker nothing; only a packet whose tag is right moves the window.
  const LinkError e = window.check(counter);
  if (e != LinkError::kOk) return e;
  std::uint8_t expected[kTagSize];
  mac.tag(packet, signed_part, expected);
  std::uint8_t diff = 0;  // constant time: no early exit on the first differing byte
  for (std::size_t i = 0; i < kTagSize; ++i) diff |= static_cast<std::uint8_t>(expected[i] ^ packet[signed_part + i]);
  if (diff != 0) return LinkError::kBadSignature;
  window.accept(counter);
  return LinkError::kOk;
}

LinkError admit(const std::uint8_t* packet, std::size_t size, const MessageAuthenticator& mac,
                ReplayWindow& window, bool require_signing, Header& header) {
  const LinkError e = parse_header(packet, size, header);
  if (e != LinkError::kOk) return e;
  if (header.is_signed()) return verify(packet, size, header, mac, window);
  return require_signing ? LinkError::kUnsigned : LinkError::kOk;
}

}  // namespace swiftlet::link
