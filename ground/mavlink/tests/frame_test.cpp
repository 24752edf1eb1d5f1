// MAVLink 2 framing against golden frames that node-mavlink 2.3.0 produced (research notes,
// ../shared/research/gcs_ecosystem.md section 2.1), signing, and everything the parser drops.
#include "swiftlet/mavlink/frame.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hex.h"
#include "sha256.h"

namespace swiftlet::mavlink {
namespace {

std::vector<std::uint8_t> hex(const std::string& h) { return testing::from_hex(h); }
std::string hex(const std::uint8_t* d, std::size_t n) { return testing::to_hex(d, n); }

SigningKey passphrase_key(const std::string& p) {
  SigningKey k{};
  ports::sha256({reinterpret_cast<const std::uint8_t*>(p.data()), p.size()}, {nullptr, 0},
                k.data());
  return k;
}

Heartbeat golden_heartbeat() {
  Heartbeat hb;
  hb.type = 2;
  hb.autopilot = 0;
  hb.base_mode = 1 | 64;
  hb.system_status = 3;
  return hb;
}

constexpr std::uint64_t kUnixAt2025Us = 1'735'689'600ull * 1'000'000ull;  // 2025-01-01 UTC

TEST(MavlinkFrame, EncodesNodeMavlinksGoldenFrames) {
  Encoder e(1, 1);
  std::uint8_t out[kMaxFrame];
  std::size_t n = e.encode(golden_heartbeat(), out, 0);
  EXPECT_EQ(hex(out, n), "fd0900000001010000000000000002004103038f4c");
  Attitude a;
  a.time_boot_ms = 123456;
  a.roll = 0.1f;
  a.pitch = -0.2f;
  a.yaw = 1.5f;
  a.rollspeed = 0.01f;
  a.pitchspeed = 0.02f;
  a.yawspeed = -0.03f;
  n = e.encode(a, out, 0);
  EXPECT_EQ(hex(out, n),
            "fd1c00000101011e000040e20100cdcccc3dcdcc4cbe0000c03f0ad7233c0ad7a33c8fc2f5bc9b75");
}

TEST(MavlinkFrame, SignsAsNodeMavlinkDoes) {
  // The golden signed frame: the heartbeat as sequence 2, link 7, stamped 2025-01-01 00:00 UTC,
  // key SHA-256("gcs-test-passphrase").
  Signing signing(passphrase_key("gcs-test-passphrase"), 7, false);
  Encoder e(1, 1, &signing);
  std::uint8_t out[kMaxFrame];
  e.encode(golden_heartbeat(), out, kUnixAt2025Us - 1000);  // sequences 0 and 1, earlier
  e.encode(golden_heartbeat(), out, kUnixAt2025Us - 500);
  const std::size_t n = e.encode(golden_heartbeat(), out, kUnixAt2025Us);
  EXPECT_EQ(hex(out, n), "fd09010002010100000000000000020041030359a00700b00795b41c2d163d861768");
  EXPECT_EQ(signing_timestamp(kUnixAt2025Us), 31561920000000ull);
  // Our timestamp never goes back, even if the clock does.
  const std::size_t m = e.encode(golden_heartbeat(), out, kUnixAt2025Us - 10'000'000);
  std::uint64_t ts = 0;
  for (std::size_t i = 6; i-- > 0;) ts = (ts << 8) | out[m - 12 + i];
  EXPECT_EQ(ts, 31561920000001ull);
}

TEST(MavlinkFrame, ParsesGoldenFramesSeveralToADatagram) {
  auto d = hex("fd0900000001010000000000000002004103038f4c");
  const auto a =
      hex("fd1c00000101011e000040e20100cdcccc3dcdcc4cbe0000c03f0ad7233c0ad7a33c8fc2f5bc9b75");
  d.insert(d.end(), a.begin(), a.end());
  Parser p;
  std::vector<std::uint32_t> ids;
  p.parse(d.data(), d.size(), 0, [&](const Frame& f) {
    ids.push_back(f.msgid);
    if (f.msgid == Attitude::kId) {
      const auto att = f.as<Attitude>();
      EXPECT_EQ(att.time_boot_ms, 123456u);
      EXPECT_FLOAT_EQ(att.yawspeed, -0.03f);
    } else {
      EXPECT_EQ(f.as<Heartbeat>().base_mode, 65);
      EXPECT_EQ(f.as<Heartbeat>().mavlink_version, 3);
    }
  });
  EXPECT_EQ(ids, (std::vector<std::uint32_t>{0, 30}));
  EXPECT_EQ(p.stats().frames, 2u);
  EXPECT_EQ(p.stats().dropped(), 0u);
}

TEST(MavlinkFrame, TrimsTrailingZerosButNeverTheFirstByteAndAcceptsLengthZero) {
  Encoder e(1, 1);
  std::uint8_t out[kMaxFrame];
  const std::size_t n = e.encode(ParamRequestList{}, out, 0);
  EXPECT_EQ(out[1], 1) << "an all-zero payload keeps one byte";
  EXPECT_EQ(n, 13u);
  // node-mavlink trims to zero bytes (a known quirk): accepted all the same.
  const auto zero = hex("fd00000000ffbe150000199f");
  Parser p;
  int seen = 0;
  p.parse(zero.data(), zero.size(), 0, [&](const Frame& f) {
    ++seen;
    EXPECT_EQ(f.msgid, ParamRequestList::kId);
    EXPECT_EQ(f.as<ParamRequestList>().target_system, 0);
  });
  EXPECT_EQ(seen, 1);
}

TEST(MavlinkFrame, DropsAndCountsWhatIsNotAGoodFrame) {
  const auto good = hex("fd0900000001010000000000000002004103038f4c");
  Parser p;
  int seen = 0;
  auto feed = [&](std::vector<std::uint8_t> d) {
    p.parse(d.data(), d.size(), 0, [&](const Frame&) { ++seen; });
  };
  auto bad_crc = good;
  bad_crc[12] ^= 1;
  feed(bad_crc);
  EXPECT_EQ(p.stats().bad_crc, 1u);
  feed(std::vector<std::uint8_t>(good.begin(), good.end() - 3));
  EXPECT_GE(p.stats().truncated, 1u);
  auto flags = good;
  flags[2] = 0x02;
  feed(flags);
  EXPECT_EQ(p.stats().bad_flags, 1u);
  auto unknown = good;
  unknown[7] = 0x10;
  unknown[8] = 0x27;  // id 10000
  feed(unknown);
  EXPECT_EQ(p.stats().unknown_id, 1u);
  feed(hex("fe0900000001000000000002000303a1b2"));  // a MAVLink 1 heartbeat
  EXPECT_EQ(p.stats().mavlink1, 1u);
  // Garbage, then a good frame in the same datagram: the frame is still found.
  auto mixed = hex("00112233");
  mixed.insert(mixed.end(), good.begin(), good.end());
  const std::uint64_t garbage_before = p.stats().garbage_bytes;
  feed(mixed);
  EXPECT_EQ(p.stats().garbage_bytes - garbage_before, 4u);
  EXPECT_EQ(seen, 1);
}

TEST(MavlinkFrame, SignedOnlyRefusesUnsignedBadlySignedReplayedAndStale) {
  const SigningKey key = passphrase_key("k");
  Signing sender_state(key, 3, false);
  Encoder sender(255, 190, &sender_state);
  Signing rx(key, 0, true);
  Parser p(&rx);
  int seen = 0;
  auto feed = [&](const std::uint8_t* d, std::size_t n, std::uint64_t now) {
    p.parse(d, n, now, [&](const Frame& f) {
      ++seen;
      EXPECT_TRUE(f.is_signed);
      EXPECT_EQ(f.link_id, 3);
    });
  };
  const std::uint64_t now = kUnixAt2025Us;
  std::uint8_t f1[kMaxFrame];
  const std::size_t n1 = sender.encode(golden_heartbeat(), f1, now);
  feed(f1, n1, now);
  EXPECT_EQ(seen, 1);
  feed(f1, n1, now);  // the same frame again
  EXPECT_EQ(p.stats().replayed, 1u);
  std::uint8_t f2[kMaxFrame];
  const std::size_t n2 = sender.encode(golden_heartbeat(), f2, now + 10);
  f2[n2 - 1] ^= 0x55;
  feed(f2, n2, now);
  EXPECT_EQ(p.stats().bad_signature, 1u);
  std::uint8_t plain[kMaxFrame];
  const std::size_t n3 = Encoder(255, 190).encode(golden_heartbeat(), plain, now);
  feed(plain, n3, now);
  EXPECT_EQ(p.stats().unsigned_refused, 1u);
  // A new stream (another link id) from more than a minute ago.
  Signing old_state(key, 9, false);
  std::uint8_t f4[kMaxFrame];
  const std::size_t n4 =
      Encoder(255, 190, &old_state).encode(golden_heartbeat(), f4, now - 61'000'000);
  feed(f4, n4, now);
  EXPECT_EQ(p.stats().too_old, 1u);
  // Wrong key.
  Signing wrong(passphrase_key("other"), 3, false);
  std::uint8_t f5[kMaxFrame];
  const std::size_t n5 = Encoder(255, 190, &wrong).encode(golden_heartbeat(), f5, now + 100);
  feed(f5, n5, now);
  EXPECT_EQ(p.stats().bad_signature, 2u);
  EXPECT_EQ(seen, 1);
  EXPECT_EQ(p.stats().signed_frames, 1u);
}

TEST(MavlinkFrame, WithoutSignedOnlyUnsignedFramesPass) {
  Signing rx(passphrase_key("k"), 0, false);
  Parser p(&rx);
  std::uint8_t plain[kMaxFrame];
  const std::size_t n = Encoder(255, 190).encode(golden_heartbeat(), plain, 0);
  int seen = 0;
  p.parse(plain, n, 0, [&](const Frame&) { ++seen; });
  EXPECT_EQ(seen, 1);
}

}  // namespace
}  // namespace swiftlet::mavlink
