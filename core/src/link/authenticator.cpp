#include "swiftlet/link/authenticator.h"

#include "swiftlet/link/byte_io.h"
#include "swiftlet/link/sender_table.h"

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

LinkError admit(const std::uint8_t* packet, std::size_t size, const MessageAuthenticator& mac,
                const SenderTable& senders, const AdmissionPolicy& policy, Header& header) {
  LinkError e = parse_header(packet, size, header);
  if (e != LinkError::kOk) return e;
  const bool allowed = policy.from_drone ? sent_by_drone(header.type) : sent_by_ground(header.type);
  if (header.from_drone() != policy.from_drone) return LinkError::kWrongDirection;
  if (!allowed) return LinkError::kUnknownType;  // e.g. a Command sent by "the drone"
  if (!header.is_signed()) return policy.require_signing ? LinkError::kUnsigned : LinkError::kOk;
  // Cheap first: a counter the window already refuses costs no HMAC (~18 000 instructions on
  // x86, scripts/count-link-instructions.sh).
  e = senders.check(header.sender, header.counter);
  if (e != LinkError::kOk) return e;
  const std::size_t signed_part = size - kTagSize;  // header | payload | counter
  std::uint8_t expected[kTagSize];
  mac.tag(packet, signed_part, expected);
  std::uint8_t diff = 0;  // constant time: no early exit on the first differing byte
  for (std::size_t i = 0; i < kTagSize; ++i)
    diff |= static_cast<std::uint8_t>(expected[i] ^ packet[signed_part + i]);
  if (diff != 0) return LinkError::kBadSignature;
  if (policy.session != 0 && header.session != policy.session) return LinkError::kWrongSession;
  return LinkError::kOk;
}

}  // namespace swiftlet::link
