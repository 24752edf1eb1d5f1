#include "hmac_sha256.h"

#if SWIFTLET_HMAC_MD
#include <mbedtls/md.h>
#endif

namespace swiftlet::ports {

#if SWIFTLET_HMAC_MD
bool hmac_sha256_md(const std::uint8_t* key, std::size_t key_size, const std::uint8_t* data,
                    std::size_t size, std::uint8_t out[32]) {
  return mbedtls_md_hmac(mbedtls_md_info_from_type(MBEDTLS_MD_SHA256), key, key_size, data, size,
                         out) == 0;
}
#endif

#if SWIFTLET_HMAC_PSA
PsaHmacKey::PsaHmacKey(const std::uint8_t* key, std::size_t key_size) {
  if (psa_crypto_init() != PSA_SUCCESS) return;
  psa_key_attributes_t attributes = PSA_KEY_ATTRIBUTES_INIT;
  psa_set_key_usage_flags(&attributes, PSA_KEY_USAGE_SIGN_MESSAGE);
  psa_set_key_algorithm(&attributes, PSA_ALG_HMAC(PSA_ALG_SHA_256));
  psa_set_key_type(&attributes, PSA_KEY_TYPE_HMAC);
  psa_key_id_t id = 0;
  if (psa_import_key(&attributes, key, key_size, &id) == PSA_SUCCESS) id_ = id;
  psa_reset_key_attributes(&attributes);
}

PsaHmacKey::~PsaHmacKey() {
  if (id_ != 0) psa_destroy_key(id_);
}

bool PsaHmacKey::compute(const std::uint8_t* data, std::size_t size, std::uint8_t out[32]) const {
  std::size_t length = 0;
  return id_ != 0 &&
         psa_mac_compute(id_, PSA_ALG_HMAC(PSA_ALG_SHA_256), data, size, out, 32, &length) ==
             PSA_SUCCESS &&
         length == 32;
}
#endif

}  // namespace swiftlet::ports
