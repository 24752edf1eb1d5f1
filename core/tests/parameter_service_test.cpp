// The parameter service across the two sides of the drone, and boot-only parameters.
#include "swiftlet/params/parameter_service.h"

#include <vector>

#include <gtest/gtest.h>

#include "swiftlet/params/parameter_blob.h"

namespace swiftlet {
namespace {

TEST(BootOnlyParameters, ChangeFreelyBeforeStartAndOnlyForTheNextStartAfter) {
  EXPECT_TRUE(param_def(ParamId::kCtlRateHz).boot_only);
  EXPECT_FALSE(param_def(ParamId::kAngRollKp).boot_only);
  ParameterTable t;
  ASSERT_EQ(t.set(ParamId::kCtlRateHz, 500.0f), ParamError::kOk);
  EXPECT_EQ(t.get(ParamId::kCtlRateHz), 500.0f);  // before start: an ordinary write
  t.start();
  const std::uint32_t v = t.version();
  ASSERT_EQ(t.set(ParamId::kCtlRateHz, 800.0f), ParamError::kOk);
  EXPECT_EQ(t.get(ParamId::kCtlRateHz), 500.0f);  // this run keeps its rate
  EXPECT_EQ(t.stored(ParamId::kCtlRateHz), 800.0f);
  EXPECT_TRUE(t.pending(ParamId::kCtlRateHz));
  EXPECT_NE(t.version(), v);  // so the comms side saves it
  ASSERT_EQ(t.set(ParamId::kAngRollKp, 4.0f), ParamError::kOk);
  EXPECT_EQ(t.get(ParamId::kAngRollKp), 4.0f);  // the others change at once
  EXPECT_FALSE(t.pending(ParamId::kAngRollKp));
  EXPECT_EQ(t.set(ParamId::kCtlRateHz, 5000.0f), ParamError::kOutOfRange);  // still range-checked
  t.reset_to_defaults();
  EXPECT_EQ(t.get(ParamId::kCtlRateHz), 500.0f);
  EXPECT_EQ(t.stored(ParamId::kCtlRateHz), 400.0f);

  // Storage keeps what the next start uses.
  ASSERT_EQ(t.set(ParamId::kCtlRateHz, 800.0f), ParamError::kOk);
  std::uint8_t blob[kParameterBlobCapacity];
  const std::size_t n = encode_parameters(t, blob, sizeof blob);
  ASSERT_GT(n, 0u);
  ParameterTable next_start;
  EXPECT_TRUE(decode_parameters(blob, n, next_start).valid);
  EXPECT_EQ(next_start.get(ParamId::kCtlRateHz), 800.0f);
}

// Both sides on one thread: the link's queues, the channel, the control side's table.
struct Service {
  link::ParamRequestQueue requests;
  link::ParamReplyQueue replies;
  ParameterChannel channel;
  ParameterTable table;
  ParameterService comms{channel, requests, replies};
  ParameterUpdates control{channel};

  Service() {
    table.start();
    control.publish(table);
  }
  void set(const char* name, float value) {
    link::ParamRequest r;
    r.kind = link::ParamRequest::Kind::kSet;
    link::copy_name(r.name, name);
    r.value = value;
    ASSERT_TRUE(requests.push(r));
  }
  void get(const char* name) {
    link::ParamRequest r;
    link::copy_name(r.name, name);
    ASSERT_TRUE(requests.push(r));
  }
  std::vector<link::ParamValueMessage> answers() {
    std::vector<link::ParamValueMessage> out;
    link::ParamValueMessage v;
    while (replies.pop(v)) out.push_back(v);
    return out;
  }
};

TEST(ParameterService, BootOnlyChangeIsRefusedArmedAndStoredDisarmed) {
  Service s;
  s.set("ctl.rate_hz", 800.0f);
  s.comms.poll();
  s.control.apply(s.table, /*disarmed=*/false);
  s.comms.poll();
  auto a = s.answers();
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].result, ParamError::kBootOnlyArmed);
  EXPECT_STREQ(to_string(a[0].result), "takes effect at the next start: disarm to change it");
  EXPECT_EQ(a[0].value, 400.0f);
  EXPECT_EQ(s.table.stored(ParamId::kCtlRateHz), 400.0f);

  s.set("ctl.rate_hz", 800.0f);
  s.comms.poll();
  s.control.apply(s.table, /*disarmed=*/true);
  s.comms.poll();
  a = s.answers();
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].result, ParamError::kOk);
  EXPECT_TRUE(a[0].boot_only);
  EXPECT_EQ(a[0].value, 800.0f);    // for the next start
  EXPECT_EQ(a[0].running, 400.0f);  // what flies now
  EXPECT_EQ(s.table.get(ParamId::kCtlRateHz), 400.0f);

  // Other parameters change in flight as before.
  s.set("ang.roll.kp", 4.5f);
  s.comms.poll();
  s.control.apply(s.table, /*disarmed=*/false);
  s.comms.poll();
  a = s.answers();
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].result, ParamError::kOk);
  EXPECT_EQ(a[0].running, 4.5f);
  EXPECT_FALSE(a[0].boot_only);
}

TEST(ParameterService, ReadsNeedNoControlStepButWaitForTheWritesBeforeThem) {
  Service s;
  s.get("ang.roll.kp");
  s.comms.poll();  // no control step at all: answered from the published table
  auto a = s.answers();
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].value, 6.0f);

  s.set("ang.roll.kp", 3.0f);
  s.get("ang.roll.kp");
  s.get("no.such");
  s.comms.poll();
  EXPECT_TRUE(s.answers().empty());  // the read waits behind the write
  EXPECT_EQ(s.comms.in_flight(), 1);
  s.control.apply(s.table, true);
  s.comms.poll();
  a = s.answers();
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].result, ParamError::kOk);
  EXPECT_EQ(a[0].value, 3.0f);
  EXPECT_EQ(a[1].value, 3.0f);  // the read after the write sees it
  EXPECT_EQ(a[2].index, 0xFFFF);
  EXPECT_EQ(a[2].result, ParamError::kUnknownName);
  EXPECT_STREQ(a[2].name, "no.such");
}

TEST(SpscQueue, WritableCountsTheFreeSlots) {
  SpscQueue<int, 4> q;  // 3 usable
  EXPECT_EQ(q.writable(), 3u);
  ASSERT_TRUE(q.push(1));
  ASSERT_TRUE(q.push(2));
  EXPECT_EQ(q.writable(), 1u);
  ASSERT_TRUE(q.push(3));
  EXPECT_EQ(q.writable(), 0u);
  EXPECT_FALSE(q.push(4));
  int v = 0;
  ASSERT_TRUE(q.pop(v));
  EXPECT_EQ(q.writable(), 1u);  // across the wrap
  ASSERT_TRUE(q.push(5));
  EXPECT_EQ(q.writable(), 0u);
}

// A slow control side (one or four changes per step) and a full reply queue lose nothing and
// keep order.
class NothingIsLost : public ::testing::TestWithParam<int> {};

TEST_P(NothingIsLost, ThroughFullQueues) {
  const int budget = GetParam();
  Service s;
  std::vector<float> sent;
  int answered = 0;
  float last = 0.0f;
  bool in_order = true;
  for (int round = 0; round < 200; ++round) {
    while (sent.size() < 150 && s.requests.can_push()) {
      const float v = 0.01f * static_cast<float>(sent.size() + 1);
      s.set("ang.roll.kp", v);
      sent.push_back(v);
    }
    s.comms.poll();
    s.control.apply(s.table, true, budget);
    if (round % 3 == 0) {  // the link drains the replies only now and then
      for (const auto& a : s.answers()) {
        in_order = in_order && a.value > last;
        last = a.value;
        ++answered;
      }
    }
  }
  for (int i = 0; i < 10; ++i) {
    s.comms.poll();
    s.control.apply(s.table, true);
    for (const auto& a : s.answers()) {
      in_order = in_order && a.value > last;
      last = a.value;
      ++answered;
    }
  }
  EXPECT_EQ(answered, 150);
  EXPECT_TRUE(in_order);
  EXPECT_FLOAT_EQ(s.table.get(ParamId::kAngRollKp), 1.5f);
}

INSTANTIATE_TEST_SUITE_P(ParameterService, NothingIsLost, ::testing::Values(1, 4));

TEST(ParameterService, DescribesTheDronesOwnDefinition) {
  ParameterTable t;
  const link::ParamValueMessage v =
      describe_parameter(t, static_cast<int>(ParamId::kCtlRateHz), ParamError::kOk);
  EXPECT_STREQ(v.name, "ctl.rate_hz");
  EXPECT_STREQ(v.unit, "Hz");
  EXPECT_EQ(v.min, 100.0f);
  EXPECT_EQ(v.max, 2000.0f);
  EXPECT_EQ(v.count, kParamCount);
  EXPECT_TRUE(v.boot_only);
}

}  // namespace
}  // namespace swiftlet
