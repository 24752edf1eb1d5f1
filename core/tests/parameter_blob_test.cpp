// The parameter table's storage blob: round trip, changed firmware, and every kind of damage.
#include "swiftlet/params/parameter_blob.h"

#include <cstring>
#include <vector>

#include <gtest/gtest.h>

namespace swiftlet {
namespace {

std::vector<std::uint8_t> blob_of(const ParameterTable& t) {
  std::vector<std::uint8_t> b(kParameterBlobCapacity);
  b.resize(encode_parameters(t, b.data(), b.size()));
  return b;
}

TEST(ParameterBlob, RoundTrip) {
  ParameterTable t;
  ASSERT_EQ(t.set("rate.roll.kp", 0.0031f), ParamError::kOk);
  ASSERT_EQ(t.set("land.touchdown_g", 0.45f), ParamError::kOk);
  const auto b = blob_of(t);
  ASSERT_EQ(b.size(), kParameterBlobCapacity);
  ParameterTable back;
  const ParameterRestore r = decode_parameters(b.data(), b.size(), back);
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.restored, kParamCount);
  EXPECT_EQ(r.unknown + r.refused, 0);
  for (int i = 0; i < kParamCount; ++i)
    EXPECT_EQ(back.get(static_cast<ParamId>(i)), t.get(static_cast<ParamId>(i)));
  EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>("123456789"), 9),
            0xCBF43926u);  // the check value
}

TEST(ParameterBlob, DamageIsRefusedWhole) {
  ParameterTable t;
  t.set("rate.roll.kp", 0.0031f);
  auto b = blob_of(t);
  ParameterTable fresh;
  for (std::size_t at : {std::size_t{0}, std::size_t{5}, std::size_t{40}, b.size() - 1}) {
    auto bad = b;
    bad[at] ^= 0x10;
    EXPECT_FALSE(decode_parameters(bad.data(), bad.size(), fresh).valid) << at;
  }
  EXPECT_FALSE(decode_parameters(b.data(), b.size() - 1, fresh).valid);
  EXPECT_FALSE(decode_parameters(b.data(), 3, fresh).valid);
  EXPECT_EQ(fresh.get(static_cast<ParamId>(find_param("rate.roll.kp"))),
            ParameterTable{}.get(static_cast<ParamId>(find_param("rate.roll.kp"))));
  std::vector<std::uint8_t> small(10);
  EXPECT_EQ(encode_parameters(t, small.data(), small.size()), 0u);
}

// A blob from another firmware: one name this one lacks, one value now out of range.
TEST(ParameterBlob, KeepsWhatItKnowsFromAnotherFirmware) {
  ParameterTable t;
  auto b = blob_of(t);
  const std::size_t first = 6, second = 6 + kParameterRecordSize;
  std::memcpy(&b[first], "no.such.parameter\0\0\0\0\0\0\0", 25);
  const float huge = 1e9f;
  std::memcpy(&b[second + 25], &huge, 4);
  const std::uint32_t crc = crc32(b.data(), b.size() - 4);
  for (std::size_t i = 0; i < 4; ++i)
    b[b.size() - 4 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  ParameterTable back;
  const ParameterRestore r = decode_parameters(b.data(), b.size(), back);
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.unknown, 1);
  EXPECT_EQ(r.refused, 1);
  EXPECT_EQ(r.restored, kParamCount - 2);
}

}  // namespace
}  // namespace swiftlet
