#include "hmac_authenticator.h"

#include <cstring>

#if SWIFTLET_HMAC_MD
#include <mbedtls/md.h>
#endif

namespace swiftlet::ports {

#if SWIFTLET_HMAC_MD
// A key longer than SHA-256's 64-byte block is replaced by its hash, as HMAC itself does (RFC
// 2104).
HmacAuthenticator::HmacAuthenticator(const std::uint8_t* key, std::size_t size) {
  if (size > key_.size()) {
    key_size_ =
        mbedtls_md(mbedtls_md_info_from_type(MBEDTLS_MD_SHA256), key, size, key_.data()) == 0 ? 32
                                                                                              : 0;
    return;
  }
  key_size_ = size;
  std::memcpy(key_.data(), key, size);
}

void HmacAuthenticator::full(const std::uint8_t* data, std::size_t size,
                             std::uint8_t out[32]) const {
  if (!hmac_sha256_md(key_.data(), key_size_, data, size, out))
    std::memset(out, 0, 32);  // never a valid tag
}
#else
HmacAuthenticator::HmacAuthenticator(const std::uint8_t* key, std::size_t size) : key_(key, size) {}

void HmacAuthenticator::full(const std::uint8_t* data, std::size_t size,
                             std::uint8_t out[32]) const {
  if (!key_.compute(data, size, out)) std::memset(out, 0, 32);  // no key store: never a valid tag
}
#endif

void HmacAuthenticator::tag(const std::uint8_t* data, std::size_t size,
                            std::uint8_t out[link::kTagSize]) const {
  std::uint8_t all[32];
  full(data, size, all);
  std::memcpy(out, all, link::kTagSize);
}

}  // namespace swiftlet::ports
