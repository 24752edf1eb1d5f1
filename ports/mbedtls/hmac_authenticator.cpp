#include "hmac_authenticator.h"

#include <cstring>

#include <mbedtls/md.h>

namespace swiftlet::ports {

HmacAuthenticator::HmacAuthenticator(const std::uint8_t* key, std::size_t size)
    : key_size_(size < 64 ? size : 64) {
  std::memcpy(key_.data(), key, key_size_);
}

void HmacAuthenticator::full(const std::uint8_t* data, std::size_t size, std::uint8_t out[32]) const {
  // mbedtls_md_hmac (mbedTLS 2.28 and 3.x): one-shot HMAC with the SHA-256 digest.
  const int rc = mbedtls_md_hmac(mbedtls_md_info_from_type(MBEDTLS_MD_SHA256), key_.data(),
                                 key_size_, data, size, out);
  if (rc != 0) std::memset(out, 0, 32);  // cannot happen for SHA-256; never a valid tag
}

void HmacAuthenticator::tag(const std::uint8_t* data, std::size_t size,
                            std::uint8_t out[link::kTagSize]) const {
  std::uint8_t all[32];
  full(data, size, all);
  std::memcpy(out, all, link::kTagSize);
}

}  // namespace swiftlet::ports
