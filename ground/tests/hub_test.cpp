// Hub: one drone link for every front-end. Sources of different kinds share one pilot rule,
// kill from anyone, a stopped source is not flown, and every listener hears every snapshot,
// text and parameter value; frames go only to listeners that want them.
#include "swiftlet/ground/hub.h"

#include <cstdio>

#include <gtest/gtest.h>

#include "swiftlet/link/authenticator.h"
#include "swiftlet/testing/test_link.h"

namespace swiftlet::ground {
namespace {

using testing::FakeUdp;

const hal::Endpoint kDroneAt{0x7f000001, 14650};

struct RecordingListener final : HubListener {
  std::vector<std::uint32_t> ticks;
  std::vector<std::string> texts, params;
  int frames = 0;
  bool frames_wanted = false;
  void on_telemetry(const ReceivedTelemetry& r) override { ticks.push_back(r.message.flight.tick); }
  void on_status_text(const link::StatusTextMessage& m) override { texts.emplace_back(m.text); }
  void on_param_value(const link::ParamValueMessage& v) override { params.emplace_back(v.name); }
  void on_frame(const std::shared_ptr<const MjpegFrame>&) override { ++frames; }
  bool wants_frames() const override { return frames_wanted; }
};

class HubTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sealer_.set_session(0x1234);
    from_drone(link::MessageType::kHeartbeat, link::HeartbeatMessage{});  // the drone answers
    run_ms(2);
    ASSERT_TRUE(hub_.connected_to_drone());
  }
  template <typename M>
  void from_drone(link::MessageType type, const M& m) {
    testing::deliver(udp_, sealer_, kDroneAt, type, m, static_cast<std::uint32_t>(now_));
  }
  void run_ms(int ms) {
    for (int i = 0; i < ms; ++i) {
      now_ += 1000;
      hub_.tick();
    }
  }
  // Commands sent since the last call, decoded.
  std::vector<link::CommandMessage> commands() {
    auto out = testing::sent_of<link::CommandMessage>(udp_.sent, link::MessageType::kCommand);
    udp_.sent.clear();
    return out;
  }
  static PilotInput sticks(float throttle, bool deadman, bool arm = true) {
    PilotInput in;
    in.throttle = throttle;
    in.deadman = deadman;
    in.arm = arm;
    return in;
  }
  // A source sending its input every 20 ms for `ms`.
  void hold(SourceId s, const PilotInput& in, int ms) {
    for (int t = 0; t < ms; t += 20) {
      hub_.pilot_input(s, in);
      run_ms(20);
    }
  }

  std::uint64_t now_ = 5'000'000;
  testing::ToyMac mac_{9};
  FakeUdp udp_;
  GroundLink link_{udp_, mac_, kDroneAt, 0};
  Hub hub_{link_, [this] { return now_; }};
  link::PacketSealer sealer_{mac_, 1'000'000, link::kDroneSender, true};
};

TEST_F(HubTest, OnePilotAcrossKindsAndTheOtherIsRefusedUntilThePilotLetsGo) {
  const SourceId page = hub_.open_source(SourceKind::kPage);
  const SourceId ros = hub_.open_source(SourceKind::kRos);
  commands();
  hold(page, sticks(0.6f, true), 200);
  EXPECT_EQ(hub_.pilot(), page);
  EXPECT_EQ(hub_.pilot_input(ros, sticks(0.9f, true)), InputResult::kNotPilot);  // page holds it
  run_ms(20);
  auto sent = commands();
  ASSERT_FALSE(sent.empty());
  EXPECT_NEAR(sent.back().throttle, 0.6f, 1e-3f);  // not ROS's 0.9
  EXPECT_EQ(to_string(hub_.kind_of(hub_.pilot())), std::string("page"));
  // The page releases its deadman (armed): nothing is sent, and ROS may take over.
  hold(page, sticks(0.6f, false), 100);
  EXPECT_TRUE(commands().empty());
  EXPECT_EQ(hub_.pilot_input(ros, sticks(0.4f, true)), InputResult::kAccepted);
  EXPECT_EQ(hub_.pilot(), ros);
  run_ms(40);
  sent = commands();
  ASSERT_FALSE(sent.empty());
  EXPECT_NEAR(sent.back().throttle, 0.4f, 1e-3f);
  EXPECT_EQ(to_string(hub_.kind_of(hub_.pilot())), std::string("ROS"));
}

TEST_F(HubTest, ASourceThatStopsSendingIsNotFlownAndAClosedOneLosesItsAuthority) {
  const SourceId ros = hub_.open_source(SourceKind::kRos);
  hold(ros, sticks(0.5f, true), 200);
  commands();
  run_ms(300);  // a ROS node killed: its last input goes stale (250 ms) and nothing more is sent
  const auto sent = commands();
  EXPECT_LE(sent.size(), 13u);  // at most the 250 ms before it went stale, at 50 Hz
  run_ms(200);
  EXPECT_TRUE(commands().empty());
  hold(ros, sticks(0.5f, true), 100);
  EXPECT_FALSE(commands().empty());
  hub_.close_source(ros);
  EXPECT_EQ(hub_.pilot(), kNoClient);
  run_ms(100);
  EXPECT_TRUE(commands().empty());
  EXPECT_EQ(hub_.pilot_input(ros, sticks(0.5f, true)),
            InputResult::kNotPilot);  // closed stays closed
}

TEST_F(HubTest, KillIsTakenFromAnySource) {
  const SourceId page = hub_.open_source(SourceKind::kPage);
  const SourceId mav = hub_.open_source(SourceKind::kMavlink);
  hold(page, sticks(0.6f, true), 100);
  commands();
  hub_.kill(mav);  // not the pilot
  hold(page, sticks(0.6f, true), 100);
  const auto sent = commands();
  ASSERT_FALSE(sent.empty());
  EXPECT_TRUE(sent.back().kill);
}

TEST_F(HubTest, EveryListenerHearsEverySnapshotTextAndParameterAndFramesOnlyWhenWanted) {
  RecordingListener a, b;
  b.frames_wanted = true;
  hub_.add_listener(&a);
  hub_.add_listener(&b);
  link::TelemetryMessage t;
  for (std::uint32_t tick = 1; tick <= 3; ++tick) {
    t.flight.tick = tick;
    from_drone(link::MessageType::kTelemetry, t);
  }
  link::StatusTextMessage text;
  std::snprintf(text.text, sizeof text.text, "ARMED");
  from_drone(link::MessageType::kStatusText, text);
  link::ParamValueMessage v;
  v.count = 1;
  link::copy_name(v.name, "rate.roll.kp");
  from_drone(link::MessageType::kParamValue, v);
  run_ms(1);  // all in one tick
  for (const RecordingListener* l : {&a, &b}) {
    EXPECT_EQ(l->ticks, (std::vector<std::uint32_t>{1, 2, 3}));
    EXPECT_EQ(l->texts, std::vector<std::string>{"ARMED"});
    EXPECT_EQ(l->params, std::vector<std::string>{"rate.roll.kp"});
  }
  EXPECT_TRUE(hub_.frames_wanted());
  hub_.publish_frame(std::make_shared<MjpegFrame>());
  EXPECT_EQ(a.frames, 0);
  EXPECT_EQ(b.frames, 1);
  hub_.remove_listener(&b);
  EXPECT_FALSE(hub_.frames_wanted());
  hub_.remove_listener(&a);
}

TEST(HubBeforeTheDroneAnswers, ParameterRequestsAreRefusedAndCounted) {
  std::uint64_t now = 1'000'000;
  testing::ToyMac mac{9};
  FakeUdp udp;
  GroundLink link{udp, mac, kDroneAt, 0};
  Hub hub{link, [&] { return now; }};
  EXPECT_FALSE(hub.list_params());
  EXPECT_FALSE(hub.get_param("rate.roll.kp"));
  EXPECT_FALSE(hub.set_param("rate.roll.kp", 0.003f));
  EXPECT_EQ(hub.stats().refused_not_connected, 3u);
}

TEST_F(HubTest, InputToCommandLatencyIsTheGridsWait) {
  const SourceId s = hub_.open_source(SourceKind::kMavlink);
  // Inputs every 40 ms, 7 ms after a command left: each waits 13 ms for the next 50 Hz slot.
  hub_.pilot_input(s, sticks(0.3f, true, false));
  for (int i = 0; i < 40 && commands().empty(); ++i) run_ms(1);  // find the grid's phase
  for (int i = 0; i < 20; ++i) {
    run_ms(7);
    hub_.pilot_input(s, sticks(0.3f, true, false));
    run_ms(33);
  }
  EXPECT_NEAR(static_cast<double>(hub_.stats().input_to_command_p50_us), 13'000.0, 1'000.0);
  EXPECT_LE(hub_.stats().input_to_command_p99_us, 20'000u);
}

}  // namespace
}  // namespace swiftlet::ground
