// The drone's task bodies (runtime/), as the firmware's tasks and `swiftlet sim` run them.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "swiftlet/math/angle.h"
#include "swiftlet/runtime/comms_task.h"
#include "swiftlet/runtime/control_task.h"
#include "swiftlet/testing/test_link.h"
#include "swiftlet/text/text_writer.h"

namespace swiftlet {
namespace {

struct LevelImu final : hal::Imu {
  std::uint64_t t = 0;
  bool read(ImuSample& s) override {
    s = {};
    s.timestamp_us = t;
    s.accel_m_s2 = {0.0f, 0.0f, -kGravity};
    s.healthy = true;
    return true;
  }
};
struct LastMotors final : hal::Motors {
  MotorOutputs last;
  void write(const MotorOutputs& o) override { last = o; }
};
struct ManualClock final : hal::Clock {
  std::uint64_t t = 1'000'000;
  std::uint64_t now_us() const override { return t; }
};

struct ControlRig {
  LevelImu imu;
  LastMotors motors;
  ManualClock clock;
  FlightController controller;
  TripleBuffer<PilotCommand> commands;
  TripleBuffer<FlightTelemetry> telemetry;
  ParameterChannel channel;
  ControlTask task{imu, motors, clock, controller, commands, telemetry, channel};
  void steps(int n) {
    for (int i = 0; i < n; ++i) {
      clock.t += static_cast<std::uint64_t>(1e6f / task.rate_hz());
      imu.t = clock.t;
      task.step();
    }
  }
};

TEST(ControlTask, StartFixesTheRateAndPublishesTheTable) {
  ControlRig r;
  ASSERT_EQ(r.controller.parameters().set(ParamId::kCtlRateHz, 800.0f),
            ParamError::kOk);  // e.g. stored
  EXPECT_EQ(r.task.start(), 800.0f);
  ParameterTable published;
  ASSERT_TRUE(r.channel.published.read(published));
  EXPECT_EQ(published.get(ParamId::kCtlRateHz), 800.0f);

  // A change from the ground (disarmed): stored for the next start; the run keeps 800 Hz.
  ASSERT_TRUE(r.channel.changes.push({ParamId::kCtlRateHz, 400.0f}));
  ASSERT_TRUE(r.channel.changes.push({ParamId::kAngRollKp, 5.0f}));
  r.steps(1);
  ParamChangeResult res;
  ASSERT_TRUE(r.channel.results.pop(res));
  EXPECT_EQ(res.result, ParamError::kOk);
  ASSERT_TRUE(r.channel.results.pop(res));
  EXPECT_EQ(res.id, ParamId::kAngRollKp);
  ASSERT_TRUE(r.channel.published.read(published));
  EXPECT_EQ(published.get(ParamId::kCtlRateHz), 800.0f);
  EXPECT_EQ(published.stored(ParamId::kCtlRateHz), 400.0f);
  EXPECT_EQ(published.get(ParamId::kAngRollKp), 5.0f);
  r.steps(800);  // one second of ticks at the rate it started with
  EXPECT_NEAR(r.controller.telemetry().loop.rate_hz, 800.0f, 1.0f);
  EXPECT_EQ(r.task.ticks(), 801u);
}

// --- CommsTask ------------------------------------------------------------------------------

struct FakeBoard final : hal::BatterySensor, hal::StatusLight, hal::Storage, hal::System {
  float pin_mv = 8000.0f;
  int battery_reads = 0;
  StatusPattern pattern = StatusPattern::kReady;
  int key_saves = 0, parameter_saves = 0, reboots = 0;
  ParameterTable saved;
  std::vector<std::string> logs;
  bool read_mv(float& mv) override {
    ++battery_reads;
    mv = pin_mv;
    return true;
  }
  void show(StatusPattern p, std::uint32_t) override { pattern = p; }
  bool save_key(const link::PairingKey&) override { return ++key_saves > 0; }
  bool save_parameters(const ParameterTable& t) override {
    saved = t;
    return ++parameter_saves > 0;
  }
  void log(hal::LogLevel, const char* text) override { logs.emplace_back(text); }
  void reboot() override { ++reboots; }
};

struct CommsRig {
  testing::ToyMac mac{3};
  testing::FakeUdp udp;
  TripleBuffer<PilotCommand> commands;
  TripleBuffer<FlightTelemetry> telemetry;
  link::ParamRequestQueue requests;
  link::ParamReplyQueue replies;
  ParameterChannel channel;
  ParameterTable table;  // the control side's
  ParameterUpdates control{channel};
  link::DroneLink link;
  ParameterService service{channel, requests, replies};
  FakeBoard board;
  ConsoleQueue console;
  CommsTask task;
  std::uint64_t now = 1'000'000;

  // `ground`: a fixed ground station the telemetry goes to (none: only to programs heard lately).
  explicit CommsRig(bool imu_ok = true, hal::Endpoint ground = {})
      : link(udp, mac, commands, telemetry, requests, replies, link_settings(ground)),
        task(CommsTaskPorts{link, service, nullptr, &board, nullptr, board, board, board, console},
             settings(imu_ok)) {
    table.start();
    control.publish(table);
    set_state(FlightState::kDisarmed);
  }
  static link::DroneLinkSettings link_settings(hal::Endpoint ground) {
    link::DroneLinkSettings s;
    s.ground = ground;
    return s;
  }
  static CommsTaskSettings settings(bool imu_ok) {
    CommsTaskSettings s;
    s.battery.divider = 1.0f;
    s.imu_ok = imu_ok;
    s.camera_name = "OV5640";
    return s;
  }
  void set_state(FlightState s) {
    FlightTelemetry t;
    t.state = s;
    telemetry.write(t);
  }
  void run_ms(int ms) {
    for (int i = 0; i < ms; ++i) {
      now += 1000;
      task.step(now);
      control.apply(table, true);
    }
  }
  bool logged(const std::string& text) const {
    for (const std::string& l : board.logs) {
      if (l.find(text) != std::string::npos) return true;
    }
    return false;
  }
};

TEST(CommsTask, ReadsTheBatteryAtTenHertzIntoTheTelemetry) {
  CommsRig r;
  r.run_ms(1000);
  EXPECT_GE(r.board.battery_reads, 10);
  EXPECT_LE(r.board.battery_reads, 11);
  EXPECT_NEAR(r.task.battery().volts(), 8.0f, 1e-4f);
  EXPECT_EQ(r.task.battery().cells(), 2);
}

// The pilot hears of a low and then a critical pack in the snapshots the ground receives.
TEST(CommsTask, SendsTheBatteryLevelInEveryTelemetrySnapshot) {
  CommsRig r(true, hal::Endpoint{0x7f000001, 14551});
  const auto last_port = [&r] {
    const auto sent =
        testing::sent_of<link::TelemetryMessage>(r.udp.sent, link::MessageType::kTelemetry);
    return sent.empty() ? link::PortReadings{} : sent.back().port;
  };
  r.board.pin_mv = 7600.0f;  // 2S at 3.8 V per cell
  r.run_ms(500);
  EXPECT_EQ(last_port().battery_cells, 2);
  EXPECT_EQ(last_port().battery_level, BatteryLevel::kOk);
  r.board.pin_mv = 6900.0f;  // 3.45 V per cell: low once the 1 s filter has followed
  r.run_ms(5000);
  EXPECT_NEAR(last_port().battery_v, 6.9f, 0.01f);
  EXPECT_EQ(last_port().battery_level, BatteryLevel::kLow);
  r.board.pin_mv = 6400.0f;  // 3.2 V per cell
  r.run_ms(5000);
  EXPECT_EQ(last_port().battery_level, BatteryLevel::kCritical);
  r.board.pin_mv = 8400.0f;  // a fresh pack
  r.run_ms(5000);
  EXPECT_EQ(last_port().battery_level, BatteryLevel::kOk);
  // Each change said once, to the ground and the log, in the words the page shows.
  std::vector<std::string> said;
  for (const link::StatusTextMessage& m :
       testing::sent_of<link::StatusTextMessage>(r.udp.sent, link::MessageType::kStatusText)) {
    if (std::string(m.text).rfind("battery", 0) == 0) {
      said.push_back(std::to_string(m.severity) + " " + m.text);
    }
  }
  // Down: low, then critical; the new pack's filtered voltage comes back up through low.
  ASSERT_EQ(said.size(), 4u);
  EXPECT_EQ(said[0], "4 battery low: 3.50 V per cell (2S) - land soon");  // 3.4998, rounded
  EXPECT_EQ(said[1], "2 battery critical: 3.30 V per cell (2S) - land now");
  EXPECT_EQ(said[2].substr(0, 15), "4 battery low: ") << said[2];
  EXPECT_EQ(said[3].substr(0, 14), "6 battery ok: ") << said[3];
  EXPECT_TRUE(r.logged("battery low: "));
}

TEST(CommsTask, SavesAChangeOnceStillForThreeSecondsAndOnlyDisarmed) {
  CommsRig r;
  r.run_ms(100);
  EXPECT_EQ(r.board.parameter_saves, 0);  // the table this run started with is not saved again
  ASSERT_EQ(r.table.set(ParamId::kCtlRateHz, 800.0f), ParamError::kOk);  // boot-only: stored
  r.set_state(FlightState::kArmed);
  r.run_ms(5000);
  EXPECT_EQ(r.board.parameter_saves, 0);  // never while armed
  EXPECT_TRUE(r.task.parameters_unsaved());
  r.set_state(FlightState::kDisarmed);
  r.run_ms(100);
  EXPECT_EQ(r.board.parameter_saves, 1);  // still for > 3 s already, disarmed now
  EXPECT_EQ(r.board.saved.stored(ParamId::kCtlRateHz), 800.0f);
  EXPECT_TRUE(r.logged("parameters saved"));

  ASSERT_EQ(r.table.set(ParamId::kAngRollKp, 5.0f), ParamError::kOk);
  r.run_ms(2900);
  EXPECT_EQ(r.board.parameter_saves, 1);
  ASSERT_EQ(r.table.set(ParamId::kAngRollKp, 5.5f), ParamError::kOk);  // still changing: wait again
  r.run_ms(2900);
  EXPECT_EQ(r.board.parameter_saves, 1);
  r.run_ms(200);
  EXPECT_EQ(r.board.parameter_saves, 2);
  EXPECT_FALSE(r.task.parameters_unsaved());
}

TEST(CommsTask, ConsoleCommandsObeyTheArmedState) {
  CommsRig r;
  r.run_ms(50);
  link::ConsoleLine key;
  key.command = link::ConsoleCommand::kKey;
  link::ConsoleLine reboot;
  reboot.command = link::ConsoleCommand::kReboot;
  r.set_state(FlightState::kArmed);
  r.run_ms(50);
  ASSERT_TRUE(r.console.push(key));
  ASSERT_TRUE(r.console.push(reboot));
  r.run_ms(1);
  EXPECT_EQ(r.board.key_saves, 0);
  EXPECT_EQ(r.board.reboots, 0);
  EXPECT_TRUE(r.logged("key refused: disarm first"));
  EXPECT_TRUE(r.logged("reboot refused: disarm first"));

  r.set_state(FlightState::kDisarmed);
  r.run_ms(50);
  ASSERT_TRUE(r.console.push(key));
  r.run_ms(1);
  EXPECT_EQ(r.board.key_saves, 1);
  EXPECT_EQ(r.board.reboots, 1);  // a new key takes effect at boot

  link::ConsoleLine status;
  status.command = link::ConsoleCommand::kStatus;
  ASSERT_TRUE(r.console.push(status));
  r.run_ms(1);
  EXPECT_TRUE(r.logged("DISARMED (arming: "));
  EXPECT_TRUE(r.logged("camera OV5640, battery 8.00 V (2 cells)"));
}

TEST(CommsTask, SaysWhatWakesTheLoopAndAnnouncesAFallBack) {
  CommsRig r;
  FlightTelemetry t;
  t.tick = 10;
  t.loop.wake = WakeSource::kDataReady;
  r.telemetry.write(t);
  r.run_ms(30);
  EXPECT_TRUE(r.logged("control loop woken by the IMU data-ready"));
  EXPECT_FALSE(r.logged("stopped"));
  t.tick = 20;
  t.loop.wake = WakeSource::kTimer;
  r.telemetry.write(t);
  r.run_ms(30);
  EXPECT_TRUE(r.logged("IMU data-ready stopped: the control loop runs on its timer"));
}

TEST(CommsTask, TheLedShowsAFailedImu) {
  CommsRig ok;
  ok.run_ms(10);
  EXPECT_EQ(ok.board.pattern, StatusPattern::kNoLink);
  CommsRig failed(/*imu_ok=*/false);
  failed.run_ms(10);
  EXPECT_EQ(failed.board.pattern, StatusPattern::kFault);
}

TEST(TextWriter, NumbersAndCutting) {
  char buf[32];
  TextWriter(buf)
      .put("v ")
      .put_fixed(7.625f, 2)
      .put(" ")
      .put_uint(0)
      .put(" ")
      .put_uint(4294967295u)
      .put(" ")
      .put_fixed(3.05f, 1);
  EXPECT_STREQ(buf, "v 7.63 0 4294967295 3.1");
  char small[6];
  TextWriter w(small);
  w.put("abcdefgh");
  EXPECT_STREQ(small, "abcde");
  EXPECT_EQ(w.size(), 5u);
  char neg[8];
  TextWriter(neg).put_fixed(-1.0f, 1);
  EXPECT_STREQ(neg, "0.0");
}

}  // namespace
}  // namespace swiftlet
