// libFuzzer target for the MAVLink 2 parser (ground/mavlink/frame.h) as the vehicle endpoint
// runs it: one datagram, parsed twice -- without a key, and signed-only with one -- and every
// accepted frame decoded as its message and encoded again. Truncated, oversized, badly checked,
// badly signed, MAVLink 1 and unknown frames must be counted and dropped, never read past.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "swiftlet/mavlink/frame.h"

namespace {

namespace mav = swiftlet::mavlink;

template <class... M>
void roundtrip(mav::MessageList<M...>, const mav::Frame& f, mav::Encoder& e) {
  auto one = [&](auto tag) {
    using T = decltype(tag);
    if (f.msgid != T::kId) return;
    std::uint8_t out[mav::kMaxFrame];
    const std::size_t n = e.encode(f.as<T>(), out, 0);
    if (n < mav::kHeaderSize + mav::kChecksumSize || n > mav::kMaxFrame) std::abort();
  };
  (one(M{}), ...);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mav::Encoder encoder(1, 1);
  mav::Parser plain;
  std::uint64_t accepted = 0;
  plain.parse(data, size, 1'800'000'000'000'000ull, [&](const mav::Frame& f) {
    if (f.payload_length > mav::kMaxPayload) std::abort();
    roundtrip(mav::KnownMessages{}, f, encoder);
    ++accepted;
  });
  if (plain.stats().frames != accepted) std::abort();
  mav::SigningKey key{};
  key[0] = 1;
  mav::Signing signing(key, 0, true);
  mav::Parser strict(&signing);
  strict.parse(data, size, 1'800'000'000'000'000ull, [&](const mav::Frame& f) {
    if (!f.is_signed) std::abort();  // signed-only lets nothing unsigned through
  });
  return 0;
}
