// MavlinkVehicle in-process: a fake drone behind the hub's link, a fake ground station in front
// (frames encoded and parsed with the codec under test, checked golden against node-mavlink in
// frame_test and the end-to-end test).
#include "swiftlet/mavlink/vehicle.h"

#include <cstring>

#include <gtest/gtest.h>

#include "swiftlet/link/authenticator.h"
#include "swiftlet/math/euler.h"
#include "swiftlet/testing/test_link.h"

namespace swiftlet::mavlink {
namespace {

using testing::FakeUdp;

const hal::Endpoint kDroneAt{0x7f000001, 14650};
const hal::Endpoint kQgc{0x7f000001, 14550};
const hal::Endpoint kOther{0x7f000001, 40000};

struct Received {
  hal::Endpoint to;
  Frame frame;
};

class VehicleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sealer_.set_session(0x1234);
    from_drone(link::MessageType::kHeartbeat, link::HeartbeatMessage{});
    run_ms(2);
    ASSERT_TRUE(hub_.connected_to_drone());
  }
  template <typename M>
  void from_drone(link::MessageType type, const M& m) {
    testing::deliver(udp_, sealer_, kDroneAt, type, m, static_cast<std::uint32_t>(now_));
  }
  void telemetry() {
    ++flight_.tick;
    flight_.timestamp_us = now_;
    link::TelemetryMessage t;
    t.flight = flight_;
    t.port.battery_v = 7.9f;
    t.port.battery_cells = battery_cells_;
    t.port.battery_level = battery_level_;
    t.port.height_m = height_;
    from_drone(link::MessageType::kTelemetry, t);
  }
  // Runs the hub and the vehicle for `ms`, the drone sending telemetry at 50 Hz while `drone_on`.
  void run_ms(int ms) {
    for (int i = 0; i < ms; ++i) {
      now_ += 1000;
      if (drone_on_ && now_ % 20'000 == 0) telemetry();
      hub_.tick();
      vehicle_.tick();
    }
  }
  template <class M>
  void from_gcs(const M& m, const hal::Endpoint& from = kQgc) {
    std::uint8_t buf[kMaxFrame];
    const std::size_t n = gcs_.encode(m, buf, unix_us_);
    vehicle_.on_datagram(from, buf, n);
  }
  template <class M>
  std::vector<M> take(const hal::Endpoint* to = nullptr) {
    std::vector<M> out;
    for (const Received& r : out_) {
      if (r.frame.msgid == M::kId && (to == nullptr || r.to == *to)) out.push_back(r.frame.as<M>());
    }
    return out;
  }
  // Status texts, chunks joined (chunks of one text share a non-zero id).
  std::vector<std::string> texts() {
    std::vector<std::string> t;
    std::uint16_t id = 0;
    for (const auto& s : take<StatusText>()) {
      if (s.id != 0 && s.id == id && s.chunk_seq > 0)
        t.back() += to_string(s.text);
      else
        t.push_back(to_string(s.text));
      id = s.id;
    }
    return t;
  }
  std::vector<link::CommandMessage> drone_commands() {
    auto out = testing::sent_of<link::CommandMessage>(udp_.sent, link::MessageType::kCommand);
    udp_.sent.clear();
    return out;
  }
  CommandLong command(std::uint16_t id, float p1 = 0, float p2 = 0, std::uint8_t confirmation = 0) {
    CommandLong c;
    c.command = id;
    c.param1 = p1;
    c.param2 = p2;
    c.target_system = 1;
    c.target_component = 1;
    c.confirmation = confirmation;
    return c;
  }
  ManualControl sticks(std::int16_t z, std::int16_t x = 0) {
    ManualControl m;
    m.target = 1;
    m.z = z;
    m.x = x;
    return m;
  }
  // The drone's table: answers to the vehicle's list request.
  void drone_answers_params() {
    const char* names[] = {"rate.roll.kp", "ctl.angle_rate_limit", "loop.telemetry_hz"};
    const float values[] = {0.003f, 300.0f, 50.0f};
    for (std::uint16_t i = 0; i < 3; ++i) {
      link::ParamValueMessage v;
      v.index = i;
      v.count = 3;
      std::strcpy(v.name, names[i]);
      v.value = values[i];
      v.type = ParamType::kFloat;
      from_drone(link::MessageType::kParamValue, v);
    }
  }

  std::uint64_t now_ = 5'000'000;
  std::uint64_t unix_us_ = 1'800'000'000'000'000ull;
  bool drone_on_ = true;
  FlightTelemetry flight_;
  float height_ = std::numeric_limits<float>::quiet_NaN();
  std::uint8_t battery_cells_ = 2;
  BatteryLevel battery_level_ = BatteryLevel::kOk;
  testing::ToyMac mac_{9};
  FakeUdp udp_;
  ground::GroundLink link_{udp_, mac_, kDroneAt, 0};
  ground::Hub hub_{link_, [this] { return now_; }};
  link::PacketSealer sealer_{mac_, 1'000'000, link::kDroneSender, true};
  std::vector<Received> out_;
  Parser gcs_parser_;
  Encoder gcs_{255, 190};
  MavlinkVehicle vehicle_{
      hub_, VehicleSettings{},
      [this](const hal::Endpoint& to, const std::uint8_t* d, std::size_t n) {
        gcs_parser_.parse(d, n, 0, [&](const Frame& f) { out_.push_back({to, f}); });
      },
      [this] { return unix_us_; }};
};

TEST_F(VehicleTest, HeartbeatsFollowTheDronesTelemetryAndSayItsState) {
  run_ms(3000);
  auto hb = take<Heartbeat>();
  ASSERT_GE(hb.size(), 2u);
  ASSERT_LE(hb.size(), 4u);  // 1 Hz
  EXPECT_EQ(hb.back().type, kMavTypeQuadrotor);
  EXPECT_EQ(hb.back().autopilot, kMavAutopilotGeneric);
  EXPECT_EQ(hb.back().base_mode & 128, 0) << "disarmed";
  EXPECT_EQ(gcs_parser_.stats().dropped(), 0u);
  flight_.state = FlightState::kArmed;
  flight_.imu_healthy = true;
  flight_.estimator_ready = true;
  out_.clear();
  run_ms(1100);
  hb = take<Heartbeat>();
  ASSERT_FALSE(hb.empty());
  EXPECT_EQ(hb.back().base_mode & 128, 128) << "armed";
  EXPECT_EQ(hb.back().system_status, 4);  // MAV_STATE_ACTIVE
  // The drone falls silent: so does the vehicle.
  drone_on_ = false;
  run_ms(200);
  out_.clear();
  run_ms(3000);
  EXPECT_TRUE(take<Heartbeat>().empty());
}

TEST_F(VehicleTest, StreamsRunAtTheirIntervalsAndSetMessageIntervalChangesThem) {
  run_ms(100);
  out_.clear();
  run_ms(1000);
  EXPECT_NEAR(static_cast<double>(take<Attitude>().size()), 25.0, 1.0);  // default 25 Hz
  EXPECT_NEAR(static_cast<double>(take<SysStatus>().size()), 2.0, 1.0);
  EXPECT_TRUE(take<Altitude>().empty()) << "no height known";
  from_gcs(command(kCmdSetMessageInterval, Attitude::kId, 100'000));
  ASSERT_EQ(take<CommandAck>().size(), 1u);
  EXPECT_EQ(take<CommandAck>()[0].result, 0);
  out_.clear();
  height_ = 1.25f;
  run_ms(1000);
  EXPECT_NEAR(static_cast<double>(take<Attitude>().size()), 10.0, 1.0);
  ASSERT_FALSE(take<Altitude>().empty());
  EXPECT_FLOAT_EQ(take<Altitude>().back().altitude_relative, 1.25f);
  from_gcs(command(kCmdSetMessageInterval, Attitude::kId, -1));
  out_.clear();
  run_ms(500);
  EXPECT_TRUE(take<Attitude>().empty());
  EXPECT_EQ(vehicle_.interval_us(Attitude::kId), 0);
  from_gcs(command(kCmdSetMessageInterval, 9999, 1000));  // not a stream
  EXPECT_EQ(take<CommandAck>().back().result, static_cast<std::uint8_t>(Result::kDenied));
}

TEST_F(VehicleTest, AttitudeAndHeadingComeFromTheDronesQuaternion) {
  // The link carries only the quaternion: roll 10 deg, pitch -5 deg, yaw 270 deg (west).
  constexpr float kDeg = 3.14159265f / 180.0f;
  flight_.attitude = quaternion_from_euler({10 * kDeg, -5 * kDeg, -90 * kDeg});
  flight_.rate_dps[0] = 45.0f;
  run_ms(1000);
  const auto a = take<Attitude>();
  ASSERT_FALSE(a.empty());
  EXPECT_NEAR(a.back().roll, 10 * kDeg, 1e-3f);
  EXPECT_NEAR(a.back().pitch, -5 * kDeg, 1e-3f);
  EXPECT_NEAR(a.back().yaw, -90 * kDeg, 1e-3f);
  EXPECT_NEAR(a.back().rollspeed, 45 * kDeg, 1e-3f);
  const auto q = take<AttitudeQuaternion>();
  ASSERT_FALSE(q.empty());
  EXPECT_NEAR(q.back().q1, flight_.attitude.w, 1e-4f);
  const auto h = take<VfrHud>();
  ASSERT_FALSE(h.empty());
  EXPECT_EQ(h.back().heading, 270);
}

TEST_F(VehicleTest, RequestMessageAnswersAutopilotVersionAfterTheAck) {
  run_ms(100);
  out_.clear();
  from_gcs(command(kCmdRequestMessage, AutopilotVersion::kId));
  ASSERT_GE(out_.size(), 2u);
  EXPECT_EQ(out_[0].frame.msgid, CommandAck::kId);
  EXPECT_EQ(out_[0].frame.as<CommandAck>().result, 0);
  EXPECT_EQ(out_[0].frame.as<CommandAck>().target_system, 255);
  EXPECT_EQ(out_[1].frame.msgid, AutopilotVersion::kId);
  const auto v = out_[1].frame.as<AutopilotVersion>();
  EXPECT_TRUE(v.capabilities & 8192) << "MAVLink 2";
  EXPECT_TRUE(v.capabilities & 131072) << "C-cast parameters";
  EXPECT_EQ(out_[1].to, kQgc);
  out_.clear();
  from_gcs(command(kCmdRequestMessage, ProtocolVersion::kId));
  ASSERT_EQ(take<ProtocolVersion>().size(), 1u);
  EXPECT_EQ(take<ProtocolVersion>()[0].min_version, 200);
}

TEST_F(VehicleTest, UnknownCommandsAreUnsupportedAndMissionsAreEmpty) {
  from_gcs(command(22 /* MAV_CMD_NAV_TAKEOFF */));
  ASSERT_EQ(take<CommandAck>().size(), 1u);
  EXPECT_EQ(take<CommandAck>()[0].result, static_cast<std::uint8_t>(Result::kUnsupported));
  MissionRequestList l;
  l.target_system = 1;
  l.mission_type = 1;  // fence
  from_gcs(l);
  ASSERT_EQ(take<MissionCount>().size(), 1u);
  EXPECT_EQ(take<MissionCount>()[0].count, 0);
  EXPECT_EQ(take<MissionCount>()[0].mission_type, 1);
  CommandLong other = command(400, 1);
  other.target_system = 7;  // another vehicle's
  from_gcs(other);
  EXPECT_EQ(take<CommandAck>().size(), 1u) << "not answered";
  EXPECT_EQ(vehicle_.stats().not_for_us, 1u);
}

TEST_F(VehicleTest, ManualControlFliesThroughThePilotGate) {
  drone_commands();
  for (int i = 0; i < 10; ++i) {
    from_gcs(sticks(400, 500));  // 40 % thrust, stick forward half
    run_ms(40);
  }
  const auto sent = drone_commands();
  ASSERT_FALSE(sent.empty());
  EXPECT_NEAR(sent.back().throttle, 0.4f, 1e-3f);
  EXPECT_NEAR(sent.back().pitch, -0.5f, 1e-3f) << "forward is nose down";
  EXPECT_FALSE(sent.back().arm);
  EXPECT_EQ(hub_.kind_of(hub_.pilot()), ground::SourceKind::kMavlink);
  run_ms(400);  // the joystick stops: nothing more goes to the drone after 250 ms
  drone_commands();
  run_ms(200);
  EXPECT_TRUE(drone_commands().empty());
}

TEST_F(VehicleTest, ArmingIsAnsweredFromTheDroneAndRetriesAreNotRepeated) {
  // Without sticks: denied, and told why.
  from_gcs(command(kCmdComponentArmDisarm, 1));
  ASSERT_EQ(take<CommandAck>().size(), 1u);
  EXPECT_EQ(take<CommandAck>()[0].result, static_cast<std::uint8_t>(Result::kDenied));
  ASSERT_FALSE(texts().empty());
  EXPECT_NE(texts().back().find("MANUAL_CONTROL"), std::string::npos) << texts().back();
  out_.clear();
  // With sticks flowing: the arm bit goes out, the drone arms, the ACK says so.
  for (int i = 0; i < 5; ++i) {
    from_gcs(sticks(0));
    run_ms(40);
  }
  from_gcs(command(kCmdComponentArmDisarm, 1));
  from_gcs(sticks(0));
  run_ms(40);
  EXPECT_TRUE(take<CommandAck>().empty()) << "not before the drone answers";
  const auto sent = drone_commands();
  ASSERT_FALSE(sent.empty());
  EXPECT_TRUE(sent.back().arm);
  from_gcs(command(kCmdComponentArmDisarm, 1, 0, 1));  // QGC's retry
  ASSERT_EQ(take<CommandAck>().size(), 1u);
  EXPECT_EQ(take<CommandAck>()[0].result, static_cast<std::uint8_t>(Result::kInProgress));
  flight_.state = FlightState::kArmed;
  from_gcs(sticks(0));
  run_ms(40);
  auto acks = take<CommandAck>();
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[1].result, static_cast<std::uint8_t>(Result::kAccepted));
  from_gcs(command(kCmdComponentArmDisarm, 1, 0, 2));  // a late retry: the same answer
  acks = take<CommandAck>();
  EXPECT_EQ(acks.back().result, static_cast<std::uint8_t>(Result::kAccepted));
  EXPECT_EQ(vehicle_.stats().command_retries, 2u);
}

TEST_F(VehicleTest, AnArmingRefusalComesBackDeniedWithTheReason) {
  for (int i = 0; i < 5; ++i) {
    from_gcs(sticks(600));  // throttle up
    run_ms(40);
  }
  from_gcs(command(kCmdComponentArmDisarm, 1));
  flight_.arm_refusal = ArmRefusal::kThrottleNotLow;
  for (int i = 0; i < 20; ++i) {
    from_gcs(sticks(600));
    run_ms(40);
  }
  const auto acks = take<CommandAck>();
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].result, static_cast<std::uint8_t>(Result::kDenied));
  ASSERT_FALSE(texts().empty());
  EXPECT_EQ(texts().back(), "arming refused: throttle not low");
}

TEST_F(VehicleTest, ForcedDisarmIsAKillFromAnySource) {
  from_gcs(command(kCmdComponentArmDisarm, 0, kForceDisarmMagic));
  ASSERT_EQ(take<CommandAck>().size(), 1u);
  EXPECT_EQ(take<CommandAck>()[0].result, 0);
  run_ms(40);
  const auto sent = drone_commands();
  ASSERT_FALSE(sent.empty());
  EXPECT_TRUE(sent.back().kill);
}

TEST_F(VehicleTest, ParametersListReadAndSetOverTheDronesTable) {
  run_ms(10);
  drone_answers_params();
  run_ms(10);
  ParamRequestList l;
  l.target_system = 1;
  from_gcs(l);
  run_ms(100);
  auto values = take<ParamValue>();
  ASSERT_EQ(values.size(), 3u);
  for (std::uint16_t i = 0; i < 3; ++i) {
    EXPECT_EQ(values[i].param_index, i);
    EXPECT_EQ(values[i].param_count, 3);
    EXPECT_EQ(values[i].param_type, kParamTypeReal32);
  }
  EXPECT_EQ(to_string(values[1].param_id), "ctl.angle_rt_lmt");
  EXPECT_FLOAT_EQ(values[0].param_value, 0.003f);
  out_.clear();
  ParamRequestRead r;
  r.target_system = 1;
  r.param_index = -1;
  set_text(r.param_id, "ctl.angle_rt_lmt");
  from_gcs(r);
  ASSERT_EQ(take<ParamValue>().size(), 1u);
  EXPECT_EQ(take<ParamValue>()[0].param_index, 1);
  // Set: goes to the drone under its own name; the drone's answer comes back to everyone.
  out_.clear();
  udp_.sent.clear();
  ParamSet s;
  s.target_system = 1;
  set_text(s.param_id, "ctl.angle_rt_lmt");
  s.param_value = 250.0f;
  s.param_type = kParamTypeReal32;
  from_gcs(s);
  const auto asked =
      testing::sent_of<link::ParamSetMessage>(udp_.sent, link::MessageType::kParamSet);
  ASSERT_EQ(asked.size(), 1u);
  EXPECT_STREQ(asked[0].name, "ctl.angle_rate_limit");
  EXPECT_FLOAT_EQ(asked[0].value, 250.0f);
  link::ParamValueMessage answer;
  answer.index = 1;
  answer.count = 3;
  std::strcpy(answer.name, "ctl.angle_rate_limit");
  answer.value = 250.0f;
  from_drone(link::MessageType::kParamValue, answer);
  run_ms(5);
  ASSERT_EQ(take<ParamValue>().size(), 1u);
  EXPECT_FLOAT_EQ(take<ParamValue>()[0].param_value, 250.0f);
  // A refused set: the stored value, and why.
  out_.clear();
  s.param_value = 5000.0f;
  from_gcs(s);
  answer.result = ParamError::kOutOfRange;
  from_drone(link::MessageType::kParamValue, answer);
  run_ms(5);
  ASSERT_EQ(take<ParamValue>().size(), 1u);
  EXPECT_FLOAT_EQ(take<ParamValue>()[0].param_value, 250.0f);
  ASSERT_FALSE(texts().empty());
  EXPECT_NE(texts().back().find("refused"), std::string::npos) << texts().back();
}

TEST_F(VehicleTest, TheTableIsAskedForOncePerDroneBoot) {
  auto lists = [&] {
    const auto n =
        testing::sent_of<link::ParamGetMessage>(udp_.sent, link::MessageType::kParamList).size();
    udp_.sent.clear();
    return n;
  };
  run_ms(50);
  EXPECT_EQ(lists(), 1u) << "asked at connection";
  drone_answers_params();
  run_ms(5000);
  EXPECT_EQ(lists(), 0u) << "complete: not asked again";
  sealer_.set_session(0x5678);  // the drone rebooted
  from_drone(link::MessageType::kHeartbeat, link::HeartbeatMessage{});
  run_ms(50);
  EXPECT_EQ(lists(), 1u) << "asked again after the reboot";
}

TEST_F(VehicleTest, LongStatusTextsGoInChunks) {
  link::StatusTextMessage m;
  m.severity = 4;
  const std::string text(75, 'a');
  std::strcpy(m.text, text.c_str());
  from_drone(link::MessageType::kStatusText, m);
  run_ms(5);
  const auto t = take<StatusText>();
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].id, t[1].id);
  EXPECT_NE(t[0].id, 0);
  EXPECT_EQ(t[0].chunk_seq, 0);
  EXPECT_EQ(t[1].chunk_seq, 1);
  EXPECT_EQ(to_string(t[0].text) + to_string(t[1].text), text);
  EXPECT_EQ(t[0].severity, 4);
}

TEST_F(VehicleTest, PeersAreLearnedBoundedAndTelemetryGoesToAll) {
  run_ms(100);
  from_gcs(Heartbeat{}, kOther);
  out_.clear();
  run_ms(1000);
  EXPECT_FALSE(take<Attitude>(&kQgc).empty());
  EXPECT_FALSE(take<Attitude>(&kOther).empty());
  for (std::uint16_t p = 1; p <= 20; ++p)
    from_gcs(Heartbeat{}, hal::Endpoint{0x7f000001, static_cast<std::uint16_t>(41000 + p)});
  EXPECT_EQ(vehicle_.stats().peers_refused, 20u - 6u);  // 8 peers at most
}

TEST_F(VehicleTest, SysStatusSaysThePrearmCheckAndTheSensors) {
  flight_.imu_healthy = true;
  flight_.estimator_ready = true;
  flight_.arm_refusal = ArmRefusal::kThrottleNotLow;
  run_ms(600);
  auto st = take<SysStatus>();
  ASSERT_FALSE(st.empty());
  constexpr std::uint32_t kPrearm = 268435456, kGyro = 1;
  EXPECT_TRUE(st.back().sensors_enabled & kPrearm);
  EXPECT_FALSE(st.back().sensors_health & kPrearm) << "a refusal: not ready to fly";
  EXPECT_TRUE(st.back().sensors_health & kGyro);
  EXPECT_EQ(st.back().voltage_battery, 7900);
  flight_.arm_refusal = ArmRefusal::kNone;
  out_.clear();
  run_ms(600);
  st = take<SysStatus>();
  ASSERT_FALSE(st.empty());
  EXPECT_TRUE(st.back().sensors_health & kPrearm);
}

// The drone's battery level as MAVLink's charge state, and a critical pack as an unhealthy
// battery sensor, which QGroundControl shows in its status and warns of.
TEST_F(VehicleTest, BatteryStatusCarriesTheDronesChargeState) {
  constexpr std::uint32_t kBatterySensor = 0x2000000;  // MAV_SYS_STATUS_SENSOR_BATTERY
  const auto seen = [this] {
    out_.clear();
    run_ms(1100);
    const auto b = take<BatteryStatus>();
    const auto st = take<SysStatus>();
    EXPECT_FALSE(b.empty());
    EXPECT_FALSE(st.empty());
    if (b.empty() || st.empty()) return std::pair<int, bool>{-1, false};
    EXPECT_EQ(b.back().voltages[0], 7900);
    return std::pair<int, bool>{b.back().charge_state,
                                (st.back().sensors_health & kBatterySensor) != 0};
  };
  EXPECT_EQ(seen(), (std::pair<int, bool>{1, true}));  // MAV_BATTERY_CHARGE_STATE_OK
  battery_level_ = BatteryLevel::kLow;
  EXPECT_EQ(seen(), (std::pair<int, bool>{2, true}));  // _LOW: warn, still healthy
  battery_level_ = BatteryLevel::kCritical;
  EXPECT_EQ(seen(), (std::pair<int, bool>{3, false}));  // _CRITICAL
  battery_cells_ = 0;
  battery_level_ = BatteryLevel::kOk;
  EXPECT_EQ(seen(), (std::pair<int, bool>{0, true}));  // _UNDEFINED: no battery sensed
}

TEST_F(VehicleTest, ThePageFlyingRefusesMavlinksSticksUntilItLetsGo) {
  const ground::SourceId page = hub_.open_source(ground::SourceKind::kPage);
  ground::PilotInput held;
  held.throttle = 0.5f;
  held.deadman = true;
  hub_.pilot_input(page, held);
  from_gcs(sticks(300));
  EXPECT_EQ(vehicle_.stats().manual_not_pilot, 1u);
  ASSERT_FALSE(texts().empty());
  EXPECT_EQ(texts().back(), "page is flying: MAVLink's sticks are refused until it lets go");
  held.deadman = false;  // the page lets go
  hub_.pilot_input(page, held);
  from_gcs(sticks(300));
  EXPECT_EQ(vehicle_.stats().manual_accepted, 1u);
  EXPECT_EQ(hub_.kind_of(hub_.pilot()), ground::SourceKind::kMavlink);
}

TEST(VehicleSigning, SignedOnlyDropsUnsignedFramesAndSignsWhatItSends) {
  std::uint64_t now = 5'000'000;
  testing::ToyMac mac{9};
  FakeUdp udp;
  ground::GroundLink link{udp, mac, kDroneAt, 0};
  ground::Hub hub{link, [&] { return now; }};
  SigningKey key{};
  key[3] = 7;
  VehicleSettings s;
  s.key = key;
  s.signed_only = true;
  std::vector<std::vector<std::uint8_t>> sent;
  const std::uint64_t unix_us = 1'800'000'000'000'000ull;
  MavlinkVehicle v{hub, s,
                   [&](const hal::Endpoint&, const std::uint8_t* d, std::size_t n) {
                     sent.emplace_back(d, d + n);
                   },
                   [&] { return unix_us; }};
  CommandLong c;
  c.command = 22;
  c.target_system = 1;
  std::uint8_t buf[kMaxFrame];
  std::size_t n = Encoder(255, 190).encode(c, buf, unix_us);
  v.on_datagram(kQgc, buf, n);
  EXPECT_TRUE(sent.empty()) << "an unsigned command is not answered";
  EXPECT_EQ(v.stats().parser.unsigned_refused, 1u);
  Signing gcs_signing(key, 1, false);
  n = Encoder(255, 190, &gcs_signing).encode(c, buf, unix_us);
  v.on_datagram(kQgc, buf, n);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0][2] & kIncompatSigned, kIncompatSigned) << "the ACK is signed";
  Signing check(key, 0, true);
  Parser p(&check);
  int acks = 0;
  p.parse(sent[0].data(), sent[0].size(), unix_us,
          [&](const Frame& f) { acks += f.msgid == CommandAck::kId; });
  EXPECT_EQ(acks, 1);
}

}  // namespace
}  // namespace swiftlet::mavlink
