// HMAC-SHA256 through the two APIs Mbed TLS has offered: the message-digest API
// (mbedtls_md_hmac: Mbed TLS 2.28 and 3.x, ESP-IDF 5.4 and 5.5) and the PSA Crypto API
// (psa_mac_compute: Mbed TLS 2.28 and 3.x built with MBEDTLS_PSA_CRYPTO_C, and the only one in
// Mbed TLS 4 / TF-PSA-Crypto, ESP-IDF 6.0). HmacAuthenticator takes the one its library offers;
// the host tests run both against RFC 4231 where the host library has them (Debian's 2.28 does).
#pragma once

#include <cstddef>
#include <cstdint>

#include <mbedtls/version.h>  // and the library's configuration (config.h in 2.28, build_info.h after)

#if MBEDTLS_VERSION_MAJOR < 4
#define SWIFTLET_HMAC_MD 1
#endif
#if MBEDTLS_VERSION_MAJOR >= 4 || defined(MBEDTLS_PSA_CRYPTO_C)
#define SWIFTLET_HMAC_PSA 1
#include <psa/crypto.h>
#endif

namespace swiftlet::ports {

#if SWIFTLET_HMAC_MD
// One-shot HMAC-SHA256 with the message-digest API; false on an error (never for SHA-256).
bool hmac_sha256_md(const std::uint8_t* key, std::size_t key_size, const std::uint8_t* data,
                    std::size_t size, std::uint8_t out[32]);
#endif

#if SWIFTLET_HMAC_PSA
// An HMAC-SHA256 key in the PSA key store (volatile: gone when this is), imported once.
class PsaHmacKey {
 public:
  PsaHmacKey(const std::uint8_t* key, std::size_t key_size);  // calls psa_crypto_init (idempotent)
  ~PsaHmacKey();
  PsaHmacKey(const PsaHmacKey&) = delete;
  PsaHmacKey& operator=(const PsaHmacKey&) = delete;

  bool ok() const { return id_ != 0; }
  bool compute(const std::uint8_t* data, std::size_t size, std::uint8_t out[32]) const;

 private:
  psa_key_id_t id_ = 0;
};
#endif

}  // namespace swiftlet::ports
