// HmacAuthenticator: the link's MessageAuthenticator with mbedTLS (Debian libmbedtls-dev on the
// host; the same library ships in ESP-IDF as the mbedtls component), HMAC-SHA256 truncated.
// Through the message-digest API where the library has it (Mbed TLS 2.28 and 3.x), else through
// PSA (Mbed TLS 4, ESP-IDF 6.0): hmac_sha256.h.
#pragma once

#include <array>
#include <cstdint>

#include "hmac_sha256.h"
#include "swiftlet/link/authenticator.h"

namespace swiftlet::ports {

class HmacAuthenticator final : public link::MessageAuthenticator {
 public:
  static constexpr std::size_t kKeySize = 32;  // the link's keys; HMAC itself takes any length
  explicit HmacAuthenticator(const std::array<std::uint8_t, kKeySize>& key)
      : HmacAuthenticator(key.data(), key.size()) {}
  HmacAuthenticator(const std::uint8_t* key, std::size_t size);
  HmacAuthenticator(const HmacAuthenticator&) = delete;  // the PSA key is one key-store slot
  HmacAuthenticator& operator=(const HmacAuthenticator&) = delete;
  void tag(const std::uint8_t* data, std::size_t size,
           std::uint8_t out[link::kTagSize]) const override;
  // The full 32-byte HMAC-SHA256, for checking against published test vectors.
  void full(const std::uint8_t* data, std::size_t size, std::uint8_t out[32]) const;

 private:
#if SWIFTLET_HMAC_MD
  std::array<std::uint8_t, 64> key_{};  // up to one SHA-256 block
  std::size_t key_size_ = 0;
#else
  PsaHmacKey key_;
#endif
};

}  // namespace swiftlet::ports
