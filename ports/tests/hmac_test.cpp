#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "hmac_authenticator.h"
#include "sha256.h"
#include "swiftlet/link/messages.h"
#include "swiftlet/link/sender_table.h"

namespace swiftlet::ports {
namespace {

// FIPS 180-2 example "abc", split across the two pieces at every point.
TEST(Sha256, MatchesTheFipsExampleHoweverItIsSplit) {
  const std::uint8_t abc[] = {'a', 'b', 'c'};
  const std::uint8_t expected[32] = {0xba, 0x78, 0x16, 0xbf, 0x8f, 0x01, 0xcf, 0xea,
                                     0x41, 0x41, 0x40, 0xde, 0x5d, 0xae, 0x22, 0x23,
                                     0xb0, 0x03, 0x61, 0xa3, 0x96, 0x17, 0x7a, 0x9c,
                                     0xb4, 0x10, 0xff, 0x61, 0xf2, 0x00, 0x15, 0xad};
  for (std::size_t cut = 0; cut <= 3; ++cut) {
    std::uint8_t out[32];
    ASSERT_TRUE(sha256({abc, cut}, {abc + cut, 3 - cut}, out));
    EXPECT_EQ(std::memcmp(out, expected, 32), 0) << "cut at " << cut;
  }
}

// RFC 4231, test case 2: key "Jefe", data "what do ya want for nothing?".
TEST(Hmac, MatchesRfc4231TestCase2) {
  const char key[] = "Jefe";
  const char data[] = "what do ya want for nothing?";
  HmacAuthenticator mac(reinterpret_cast<const std::uint8_t*>(key), 4);
  std::uint8_t out[32];
  mac.full(reinterpret_cast<const std::uint8_t*>(data), std::strlen(data), out);
  const std::uint8_t expected[32] = {0x5b, 0xdc, 0xc1, 0x46, 0xbf, 0x60, 0x75, 0x4e,
                                     0x6a, 0x04, 0x24, 0x26, 0x08, 0x95, 0x75, 0xc7,
                                     0x5a, 0x00, 0x3f, 0x08, 0x9d, 0x27, 0x39, 0x83,
                                     0x9d, 0xec, 0x58, 0xb9, 0x64, 0xec, 0x38, 0x43};
  EXPECT_EQ(std::memcmp(out, expected, 32), 0);
  std::uint8_t tag[link::kTagSize];
  mac.tag(reinterpret_cast<const std::uint8_t*>(data), std::strlen(data), tag);
  EXPECT_EQ(std::memcmp(tag, expected, link::kTagSize), 0);  // truncation keeps the first bytes
}

// Both library paths (hmac_sha256.h) on the same vectors: RFC 4231 case 2, and case 6 whose
// 131-byte key is longer than a block (hashed first).
TEST(Hmac, BothLibraryApisGiveTheRfc4231Results) {
  const char* data2 = "what do ya want for nothing?";
  const std::uint8_t expected2[32] = {0x5b, 0xdc, 0xc1, 0x46, 0xbf, 0x60, 0x75, 0x4e,
                                      0x6a, 0x04, 0x24, 0x26, 0x08, 0x95, 0x75, 0xc7,
                                      0x5a, 0x00, 0x3f, 0x08, 0x9d, 0x27, 0x39, 0x83,
                                      0x9d, 0xec, 0x58, 0xb9, 0x64, 0xec, 0x38, 0x43};
  std::vector<std::uint8_t> key6(131, 0xaa);
  const char* data6 = "Test Using Larger Than Block-Size Key - Hash Key First";
  const std::uint8_t expected6[32] = {0x60, 0xe4, 0x31, 0x59, 0x1e, 0xe0, 0xb6, 0x7f,
                                      0x0d, 0x8a, 0x26, 0xaa, 0xcb, 0xf5, 0xb7, 0x7f,
                                      0x8e, 0x0b, 0xc6, 0x21, 0x37, 0x28, 0xc5, 0x14,
                                      0x05, 0x46, 0x04, 0x0f, 0x0e, 0xe3, 0x7f, 0x54};
  const auto* jefe = reinterpret_cast<const std::uint8_t*>("Jefe");
  std::uint8_t out[32];
  int paths = 0;
#if SWIFTLET_HMAC_MD
  ASSERT_TRUE(hmac_sha256_md(jefe, 4, reinterpret_cast<const std::uint8_t*>(data2),
                             std::strlen(data2), out));
  EXPECT_EQ(std::memcmp(out, expected2, 32), 0);
  ASSERT_TRUE(hmac_sha256_md(key6.data(), key6.size(), reinterpret_cast<const std::uint8_t*>(data6),
                             std::strlen(data6), out));
  EXPECT_EQ(std::memcmp(out, expected6, 32), 0);
  ++paths;
#endif
#if SWIFTLET_HMAC_PSA
  const PsaHmacKey k2(jefe, 4);
  ASSERT_TRUE(k2.ok());
  ASSERT_TRUE(k2.compute(reinterpret_cast<const std::uint8_t*>(data2), std::strlen(data2), out));
  EXPECT_EQ(std::memcmp(out, expected2, 32), 0);
  const PsaHmacKey k6(key6.data(), key6.size());
  ASSERT_TRUE(k6.compute(reinterpret_cast<const std::uint8_t*>(data6), std::strlen(data6), out));
  EXPECT_EQ(std::memcmp(out, expected6, 32), 0);
  ++paths;
#endif
  HmacAuthenticator long_key(key6.data(), key6.size());  // the authenticator itself, past a block
  long_key.full(reinterpret_cast<const std::uint8_t*>(data6), std::strlen(data6), out);
  EXPECT_EQ(std::memcmp(out, expected6, 32), 0);
  if (paths < 2)
    GTEST_SKIP() << "this host's Mbed TLS offers only one of the two HMAC APIs (" << paths
                 << " tested)";
}

TEST(Hmac, SignedCommandVerifiesOnlyWithTheRightKey) {
  std::array<std::uint8_t, 32> key{}, wrong{};
  for (std::size_t i = 0; i < 32; ++i) {
    key[i] = static_cast<std::uint8_t>(i * 7 + 1);
    wrong[i] = key[i];
  }
  wrong[31] ^= 1;
  const HmacAuthenticator mac(key), other(wrong);
  std::uint8_t payload[link::kCommandPayloadSize];
  link::CommandMessage c;
  c.arm = true;
  link::encode(c, payload, sizeof payload);
  link::Header framing;
  framing.type = link::MessageType::kCommand;
  framing.flags = link::kFlagSigned;
  framing.sender = 5;
  framing.session = 9;
  std::vector<std::uint8_t> p(link::kMaxPacket);
  const std::size_t n = link::frame(framing, payload, sizeof payload, p.data(), p.size());
  p.resize(link::sign(p.data(), n, 42, mac));
  link::Header h;
  link::SenderTable senders;
  link::AdmissionPolicy at_drone;
  at_drone.session = 9;
  EXPECT_EQ(link::admit(p.data(), p.size(), other, senders, at_drone, h),
            link::LinkError::kBadSignature);
  EXPECT_EQ(link::admit(p.data(), p.size(), mac, senders, at_drone, h), link::LinkError::kOk);
  EXPECT_EQ(h.counter, 42u);
}

}  // namespace
}  // namespace swiftlet::ports
