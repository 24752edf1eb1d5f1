// SHA-256 over one or more pieces, on mbedTLS's message-digest API (the same on 2.28 and 3.x).
// For MAVLink 2 signing, whose signature is a truncated SHA-256 of key || frame, not an HMAC.
#pragma once

#include <cstddef>
#include <cstdint>

namespace swiftlet::ports {

struct ByteSpan {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

// out = SHA-256(a || b); false only if mbedTLS lacks SHA-256 (then out is zeros).
bool sha256(ByteSpan a, ByteSpan b, std::uint8_t out[32]);

}  // namespace swiftlet::ports
