#include "sha256.h"

#include <cstring>

#include <mbedtls/md.h>

namespace swiftlet::ports {

bool sha256(ByteSpan a, ByteSpan b, std::uint8_t out[32]) {
  mbedtls_md_context_t ctx;
  mbedtls_md_init(&ctx);
  const mbedtls_md_info_t* info = mbedtls_md_info_from_type(MBEDTLS_MD_SHA256);
  const bool ok = info != nullptr && mbedtls_md_setup(&ctx, info, 0) == 0 &&
                  mbedtls_md_starts(&ctx) == 0 && mbedtls_md_update(&ctx, a.data, a.size) == 0 &&
                  mbedtls_md_update(&ctx, b.data, b.size) == 0 && mbedtls_md_finish(&ctx, out) == 0;
  mbedtls_md_free(&ctx);
  if (!ok) std::memset(out, 0, 32);
  return ok;
}

}  // namespace swiftlet::ports
