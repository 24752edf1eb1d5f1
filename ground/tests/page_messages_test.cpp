// The page's WebSocket messages: each kind parses; everything malformed is refused with a reason.
#include "swiftlet/ground/page_messages.h"

#include <gtest/gtest.h>

namespace swiftlet::ground {
namespace {

TEST(PageMessages, PilotInput) {
  const auto r = parse_page_message(
      R"({"t":"pilot","throttle":0.5,"roll":-0.25,"pitch":0.1,"yaw":0,"arm":true,"deadman":true,"mode":"rate"})");
  ASSERT_TRUE(r.ok) << r.error;
  const PilotInput& in = std::get<PilotMessage>(r.message).input;
  EXPECT_FLOAT_EQ(in.throttle, 0.5f);
  EXPECT_FLOAT_EQ(in.roll, -0.25f);
  EXPECT_TRUE(in.arm && in.deadman);
  EXPECT_EQ(in.mode, FlightMode::kRate);
}

TEST(PageMessages, OtherKinds) {
  EXPECT_TRUE(std::holds_alternative<KillMessage>(parse_page_message(R"({"t":"kill"})").message));
  EXPECT_TRUE(std::holds_alternative<ParamListRequest>(
      parse_page_message(R"({"t":"param_list"})").message));
  const auto get = parse_page_message(R"({"t":"param_get","name":"pid.roll.kp"})");
  ASSERT_TRUE(get.ok);
  EXPECT_EQ(std::get<ParamGetRequest>(get.message).name, "pid.roll.kp");
  const auto set = parse_page_message(R"({"t":"param_set","name":"pid.roll.kp","value":0.07})");
  ASSERT_TRUE(set.ok);
  EXPECT_FLOAT_EQ(std::get<ParamSetRequest>(set.message).value, 0.07f);
  // The page's clock in full double precision (a float would round 3 hours of ms to 1 ms).
  const auto clock = parse_page_message(R"({"t":"clock","page_ms":10800000.125})");
  ASSERT_TRUE(clock.ok);
  EXPECT_EQ(std::get<ClockRequest>(clock.message).page_ms, 10800000.125);
}

TEST(PageMessages, MalformedIsRefusedWithAReason) {
  const std::pair<const char*, const char*> cases[] = {
      {"", "not JSON"},
      {"{\"t\":", "not JSON"},
      {"[1,2]", "not a JSON object"},
      {"{}", "no message type"},
      {R"({"t":5})", "no message type"},
      {R"({"t":"fly"})", "unknown message type"},
      {R"({"t":"clock"})", "'page_ms'"},
      {R"({"t":"clock","page_ms":"now"})", "'page_ms'"},
      {R"({"t":"pilot","roll":0,"pitch":0,"yaw":0,"arm":true,"deadman":true})", "'throttle'"},
      {R"({"t":"pilot","throttle":"0.5","roll":0,"pitch":0,"yaw":0,"arm":true,"deadman":true})",
       "'throttle'"},
      {R"({"t":"pilot","throttle":1e999,"roll":0,"pitch":0,"yaw":0,"arm":true,"deadman":true})",
       "not JSON"},
      {R"({"t":"pilot","throttle":0,"roll":0,"pitch":0,"yaw":0,"arm":1,"deadman":true})", "'arm'"},
      {R"({"t":"pilot","throttle":0,"roll":0,"pitch":0,"yaw":0,"arm":true,"deadman":true,"mode":"3d"})",
       "'mode'"},
      {R"({"t":"param_get"})", "'name'"},
      {R"({"t":"param_get","name":""})", "'name'"},
      {R"({"t":"param_get","name":"abcdefghijklmnopqrstuvwxy"})", "'name'"},  // 25 > 24
      {R"({"t":"param_set","name":"pid.roll.kp"})", "'value'"},
      {R"({"t":"param_set","name":"pid.roll.kp","value":1e300})", "'value'"},
  };
  for (const auto& [text, why] : cases) {
    const auto r = parse_page_message(text);
    EXPECT_FALSE(r.ok) << text;
    EXPECT_NE(r.error.find(why), std::string::npos) << text << " -> " << r.error;
  }
}

TEST(PageMessages, BinaryGarbageIsRefused) {
  std::string junk(200, '\0');
  for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<char>(i * 37);
  EXPECT_FALSE(parse_page_message(junk).ok);
}

}  // namespace
}  // namespace swiftlet::ground
