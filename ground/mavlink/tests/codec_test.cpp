// The codec's tables against MAVLink's XML: CRC_EXTRA computed from each field list equals the
// value computed from message_definitions (mavlink/mavlink de1e078, kCrcExtra), and the payload
// lengths are the XML's; the checksum is CRC-16/MCRF4XX; fields round-trip and short payloads
// read as zeros.
#include "swiftlet/mavlink/codec.h"

#include <gtest/gtest.h>

namespace swiftlet::mavlink {
namespace {

template <class M>
void check_crc_extra() {
  EXPECT_EQ(computed_crc_extra<M>(), M::kCrcExtra) << M::kName;
}
template <class... M>
void check_crc_extra(MessageList<M...>) {
  (check_crc_extra<M>(), ...);
}

TEST(MavlinkCodec, CrcExtraFromTheFieldListsIsTheXmls) { check_crc_extra(KnownMessages{}); }

TEST(MavlinkCodec, PayloadLengthsAreTheXmls) {
  // (id, without extensions, with) from the XML, as the devguide's serialization rules give.
  const struct {
    std::uint32_t id;
    int base, full;
  } expected[] = {{0, 9, 9},     {1, 31, 43},  {2, 12, 12},   {20, 20, 20},  {21, 2, 2},
                  {22, 25, 25},  {23, 23, 23}, {30, 28, 28},  {31, 32, 48},  {43, 2, 3},
                  {44, 4, 9},    {47, 3, 8},   {69, 11, 30},  {74, 20, 20},  {75, 35, 35},
                  {76, 33, 33},  {77, 3, 10},  {105, 62, 63}, {141, 32, 32}, {147, 36, 54},
                  {148, 60, 78}, {244, 6, 6},  {253, 51, 54}, {300, 22, 22}};
  for (const auto& e : expected) {
    const MessageInfo* m = find_message(e.id);
    ASSERT_NE(m, nullptr) << e.id;
    EXPECT_EQ(m->base_length, e.base) << m->name;
    EXPECT_EQ(m->full_length, e.full) << m->name;
  }
  EXPECT_EQ(find_message(9999), nullptr);
}

TEST(MavlinkCodec, ChecksumIsCrc16Mcrf4xx) {
  // The catalogue's check value for CRC-16/MCRF4XX over "123456789".
  const char* s = "123456789";
  Crc16 whole;
  whole.add(reinterpret_cast<const std::uint8_t*>(s), 9);
  EXPECT_EQ(whole.value(), 0x6F91);
  Crc16 pieces;
  pieces.add(reinterpret_cast<const std::uint8_t*>(s), 4);
  for (int i = 4; i < 9; ++i) pieces.add(static_cast<std::uint8_t>(s[i]));
  EXPECT_EQ(pieces.value(), 0x6F91);
}

TEST(MavlinkCodec, FieldsRoundTripAndAShortPayloadReadsAsZeros) {
  CommandLong c;
  c.param1 = 1.5f;
  c.param7 = -3.25f;
  c.command = 400;
  c.target_system = 1;
  c.target_component = 1;
  c.confirmation = 2;
  std::uint8_t buf[kMaxPayload];
  const std::size_t n = encode_payload(c, buf);
  ASSERT_EQ(n, 33u);
  EXPECT_EQ(buf[28], 400 & 0xFF);  // command after the seven floats, little-endian
  EXPECT_EQ(buf[29], 400 >> 8);
  const auto back = decode_payload<CommandLong>(buf, n);
  EXPECT_EQ(back.param1, 1.5f);
  EXPECT_EQ(back.param7, -3.25f);
  EXPECT_EQ(back.command, 400);
  EXPECT_EQ(back.confirmation, 2);
  const auto cut = decode_payload<CommandLong>(buf, 30);  // trimmed: the last 3 bytes are zero
  EXPECT_EQ(cut.command, 400);
  EXPECT_EQ(cut.target_system, 0);
  EXPECT_EQ(cut.confirmation, 0);

  StatusText t;
  EXPECT_TRUE(set_text(t.text, "arming refused: throttle not low"));
  EXPECT_EQ(to_string(t.text), "arming refused: throttle not low");
  EXPECT_FALSE(set_text(t.text, std::string(51, 'x')));
  EXPECT_EQ(to_string(t.text), std::string(50, 'x'));  // all 50, no NUL
}

}  // namespace
}  // namespace swiftlet::mavlink
