// GroundStation between a page (a real WebSocket on loopback) and a drone (DroneLink over an
// in-memory link): sticks reach the drone only with the deadman, a closed page stops the
// commands, malformed messages are answered, parameters set from the page read back.
#include "swiftlet/ground/ground_station.h"

#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "http_server_fixture.h"
#include "swiftlet/link/authenticator.h"
#include "swiftlet/link/drone_link.h"
#include "swiftlet/testing/drone_parameters.h"
#include "swiftlet/testing/test_link.h"

namespace swiftlet::ground {
namespace {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
using nlohmann::json;
using namespace std::chrono_literals;
using testing::FakeUdp;

const hal::Endpoint kDroneAt{0x7f000001, 14650}, kGroundAt{0x7f000001, 40000};

// Drone and ground station, stepped together on the server's thread with a simulated clock.
class GroundStationTest : public HttpServerTest {
 protected:
  void SetUp() override {
    HttpServerTest::SetUp();
    on_io([this] {
      hub_ = std::make_unique<Hub>(ground_link_, [this] { return now_; });
      station_ = std::make_unique<GroundStation>(*hub_, *server_);
    });
    run_ms(5);  // hello, the drone's answer with its session, hello again: connected
    ASSERT_TRUE(ground_link_.has_session());
  }
  void TearDown() override {
    on_io([this] {
      station_.reset();
      hub_.reset();
    });
    HttpServerTest::TearDown();
  }
  void on_io(const std::function<void()>& f) {
    std::promise<void> done;
    asio::post(io_, [&] {
      f();
      done.set_value();
    });
    done.get_future().wait();
  }
  // Advances the clock by `ms` in 1 ms steps: the drone link, its parameter service and the
  // station each step, datagrams carried between them.
  void run_ms(int ms) {
    on_io([&] {
      for (int i = 0; i < ms; ++i) {
        now_ += 1000;
        hub_->tick();
        carry(ground_udp_, drone_udp_, kGroundAt);
        drone_link_.poll(now_);
        drone_params_.serve();
        PilotCommand c;
        if (commands_.read(c) && c.sequence != last_sequence_) {
          last_sequence_ = c.sequence;
          ++commands_seen_;
          last_command_ = c;
        }
        carry(drone_udp_, ground_udp_, kDroneAt);
      }
    });
  }
  static void carry(FakeUdp& from, FakeUdp& to, const hal::Endpoint& sender) {
    for (auto& d : from.sent) to.inbox.push_back({sender, d.bytes});
    from.sent.clear();
  }
  std::unique_ptr<websocket::stream<tcp::socket>> open_page() {
    auto c = std::make_unique<websocket::stream<tcp::socket>>(client_io_);
    c->next_layer().connect({asio::ip::make_address("127.0.0.1"), server_->port()});
    c->handshake("127.0.0.1", "/ws");
    return c;
  }
  static void say(websocket::stream<tcp::socket>& c, const json& j) {
    c.text(true);
    c.write(asio::buffer(j.dump()));
  }
  // Reads messages until one of type `t` (others, e.g. telemetry, are skipped); of a batch
  // (a JSON array of snapshots), the newest.
  static json await(websocket::stream<tcp::socket>& c, const std::string& t,
                    int max_messages = 500) {
    for (int i = 0; i < max_messages; ++i) {
      json found;
      for (const json& j : read_messages(c)) {
        if (j.value("t", "") == t) found = j;  // value(): the first message is {} (no "t")
      }
      if (!found.is_null()) return found;
    }
    return {};
  }
  // One WebSocket message: a message, or each of a batch.
  static std::vector<json> read_messages(websocket::stream<tcp::socket>& c) {
    beast::flat_buffer b;
    c.read(b);
    json j = json::parse(beast::buffers_to_string(b.data()));
    if (!j.is_array()) return {j};
    return std::vector<json>(j.begin(), j.end());
  }
  static json pilot(float throttle, bool arm, bool deadman) {
    return {{"t", "pilot"}, {"throttle", throttle}, {"roll", 0.0},        {"pitch", 0.0},
            {"yaw", 0.0},   {"arm", arm},           {"deadman", deadman}, {"mode", "angle"}};
  }
  // A datagram as the fixture's drone would sign it (its session; counters far above its own),
  // handed to the station, which then runs 5 ms.
  template <typename M>
  void from_drone(link::MessageType type, const M& m) {
    std::uint8_t payload[link::kMaxPacket], packet[link::kMaxPacket];
    const std::size_t n = link::encode(m, payload, sizeof payload);
    const std::size_t size = drone_sealer_.seal(type, payload, n, 0, packet, sizeof packet);
    ASSERT_GT(size, 0u);
    on_io([&] {
      ground_udp_.inbox.push_back({kDroneAt, std::vector<std::uint8_t>(packet, packet + size)});
    });
    run_ms(5);
  }
  static link::PacketSealer fixture_drone_sealer(const link::MessageAuthenticator& mac) {
    link::PacketSealer s(mac, 1'000'000, link::kDroneSender, true);
    s.set_session(link::DroneLinkSettings{}.session);  // the fixture drone's
    return s;
  }
  // Lets the page's message reach the server's thread.
  void settle() {
    const std::uint64_t seen = stats().ws_messages;
    for (int i = 0; i < 2000 && stats().ws_messages == seen; ++i) std::this_thread::sleep_for(1ms);
  }

  std::uint64_t now_ = 1'000'000;
  testing::ToyMac mac_{5};
  FakeUdp ground_udp_, drone_udp_;
  GroundLink ground_link_{ground_udp_, mac_, kDroneAt, 0};
  TripleBuffer<PilotCommand> commands_;
  TripleBuffer<FlightTelemetry> telemetry_;
  link::ParamRequestQueue requests_;
  link::ParamReplyQueue replies_;
  swiftlet::testing::DroneParameters drone_params_{requests_, replies_};
  ParameterTable& params_ = drone_params_.table;
  link::DroneLink drone_link_{drone_udp_, mac_, commands_, telemetry_, requests_, replies_, {}};
  link::PacketSealer drone_sealer_ = fixture_drone_sealer(mac_);
  std::unique_ptr<Hub> hub_;
  std::unique_ptr<GroundStation> station_;
  asio::io_context client_io_;
  std::uint32_t last_sequence_ = 0;
  int commands_seen_ = 0;
  PilotCommand last_command_;
};

TEST_F(GroundStationTest, PageFliesOnlyWithDeadmanAndClosingItStopsTheCommands) {
  auto page = open_page();
  EXPECT_GT(await(*page, "hello")["client"].get<int>(), 0);
  run_ms(200);
  EXPECT_EQ(commands_seen_, 0);  // no page input yet: nothing is sent
  say(*page, pilot(0.6f, true, false));
  settle();
  run_ms(200);
  EXPECT_EQ(commands_seen_, 0);  // armed without the deadman: still nothing
  say(*page, pilot(0.6f, true, true));
  settle();
  run_ms(100);
  EXPECT_GE(commands_seen_, 4);  // 50 Hz
  EXPECT_NEAR(last_command_.throttle, 0.6f, 1e-3f);
  EXPECT_TRUE(last_command_.arm);
  // The page has not read for a while: older snapshots (in batches) come before the live one.
  bool live = false;
  for (int i = 0; i < 12 && !live; ++i)
    live = await(*page, "telemetry")["pilot"]["live"].get<bool>();
  EXPECT_TRUE(live);
  page->close(websocket::close_code::normal);
  for (int i = 0; i < 2000 && stats().ws_clients != 0; ++i) std::this_thread::sleep_for(1ms);
  const int before = commands_seen_;
  run_ms(500);
  EXPECT_EQ(commands_seen_, before);  // page gone: the drone's failsafe takes over
  EXPECT_EQ(hub_->gate().pilot(), kNoClient);
}

// Two or more snapshots in one tick (a delayed tick, a burst off the radio) all reach the page,
// each once, in order: its recorder writes every one (before, the station published only the
// newest and a flight log at 50 Hz had ~47 rows a second).
TEST_F(GroundStationTest, EverySnapshotReachesThePageEvenSeveralInOneTick) {
  auto page = open_page();
  await(*page, "hello");
  link::TelemetryMessage t;
  std::uint8_t payload[link::kMaxPacket], packet[link::kMaxPacket];
  on_io([&] {
    for (std::uint32_t tick = 7001; tick <= 7003; ++tick) {
      t.flight.tick = tick;
      const std::size_t n = link::encode(t, payload, sizeof payload);
      const std::size_t size = drone_sealer_.seal(link::MessageType::kTelemetry, payload, n, tick,
                                                  packet, sizeof packet);
      ground_udp_.inbox.push_back({kDroneAt, std::vector<std::uint8_t>(packet, packet + size)});
    }
  });
  run_ms(1);  // one tick takes all three
  std::vector<std::uint32_t> ticks;
  for (int i = 0; i < 100 && ticks.size() < 3; ++i) {
    for (const json& j : read_messages(*page)) {
      if (j.value("t", "") != "telemetry") continue;
      // the log row starts "tick,..."
      const auto tick = static_cast<std::uint32_t>(std::stoul(j["log"].get<std::string>()));
      if (tick >= 7001) ticks.push_back(tick);
    }
  }
  EXPECT_EQ(ticks, (std::vector<std::uint32_t>{7001, 7002, 7003}));
}

TEST_F(GroundStationTest, MalformedMessagesAreAnsweredAndCounted) {
  auto page = open_page();
  await(*page, "hello");
  page->text(true);
  page->write(asio::buffer(std::string("{not json")));
  EXPECT_EQ(await(*page, "error")["why"], "not JSON");
  say(*page, pilot(1.5f, true, true));
  EXPECT_NE(await(*page, "error")["why"].get<std::string>().find("out of range"),
            std::string::npos);
  run_ms(100);
  EXPECT_EQ(commands_seen_, 0);
  EXPECT_EQ(station_->stats().page_refused, 2u);
}

// A message type of 31 ASCII bytes and a two-byte character: the refusal quotes the type cut at
// 32 bytes, which once split the character, made json::dump() throw and ended the process.
TEST_F(GroundStationTest, AMessageTypeCutInsideAUtf8CharacterIsRefusedAndTheStationLives) {
  auto page = open_page();
  await(*page, "hello");
  const std::string type = std::string(31, 'a') + "\xc3\xa9" + "bbbb";
  page->text(true);
  page->write(asio::buffer(R"({"t":")" + type + R"("})"));
  const json e = await(*page, "error");
  EXPECT_EQ(e["why"].get<std::string>(), "unknown message type '" + std::string(31, 'a') + "'");
  // The same page still flies: its session and the station are both alive.
  say(*page, pilot(0.3f, false, true));
  settle();
  run_ms(100);
  EXPECT_GE(commands_seen_, 1);
  EXPECT_EQ(stats().handler_errors, 0u);
}

// A status text from the drone that is not UTF-8 reaches the pages with U+FFFD in place of the
// bad bytes, instead of throwing out of the station's tick.
TEST_F(GroundStationTest, AStatusTextThatIsNotUtf8ReachesThePageReplaced) {
  auto page = open_page();
  await(*page, "hello");
  link::StatusTextMessage m;
  m.severity = 4;
  std::snprintf(m.text, sizeof m.text, "motor \xff\xfe hot");
  from_drone(link::MessageType::kStatusText, m);
  const json st = await(*page, "status");
  EXPECT_EQ(st["text"].get<std::string>(), "motor \xef\xbf\xbd\xef\xbf\xbd hot");
}

// The page shows what the drone says about a parameter, not this build's table: a parameter
// only the drone's firmware has arrives with its own range, default, unit and description.
TEST_F(GroundStationTest, ParameterDescriptionsComeFromTheDrone) {
  auto page = open_page();
  await(*page, "hello");
  link::ParamValueMessage v;
  v.index = 100;
  v.count = 101;
  link::copy_name(v.name, "new.firmware_only");
  v.value = 2.5f;
  v.default_value = 2.0f;
  v.min = 1.0f;
  v.max = 4.0f;
  std::snprintf(v.unit, sizeof v.unit, "furlong");
  std::snprintf(v.description, sizeof v.description, "a parameter only the drone's firmware knows");
  v.boot_only = true;
  v.running = 3.0f;  // 2.5 is for the next start
  from_drone(link::MessageType::kParamValue, v);
  const json p = await(*page, "param");
  EXPECT_EQ(p["name"], "new.firmware_only");
  EXPECT_EQ(p["description"], "a parameter only the drone's firmware knows");
  EXPECT_EQ(p["unit"], "furlong");
  EXPECT_NEAR(p["default"].get<double>(), 2.0, 1e-6);
  EXPECT_NEAR(p["min"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(p["max"].get<double>(), 4.0, 1e-6);
  EXPECT_TRUE(p["boot_only"].get<bool>());
  EXPECT_NEAR(p["running"].get<double>(), 3.0, 1e-6);
}

TEST_F(GroundStationTest, ParameterSetFromThePageReadsBack) {
  auto page = open_page();
  await(*page, "hello");
  say(*page, {{"t", "param_set"}, {"name", "rate.roll.kp"}, {"value", 0.004}});
  settle();
  run_ms(50);
  const json v = await(*page, "param");
  EXPECT_EQ(v["name"], "rate.roll.kp");
  EXPECT_EQ(v["result"], to_string(ParamError::kOk));
  EXPECT_NEAR(v["value"].get<double>(), 0.004, 1e-6);
  EXPECT_TRUE(v.contains("description"));
  EXPECT_NEAR(params_.get(static_cast<ParamId>(find_param("rate.roll.kp"))), 0.004f, 1e-6f);
  say(*page, {{"t", "param_set"}, {"name", "rate.roll.kp"}, {"value", 1e6}});
  settle();
  run_ms(50);
  EXPECT_EQ(await(*page, "param")["result"], to_string(ParamError::kOutOfRange));
  say(*page, {{"t", "param_list"}});
  settle();
  run_ms(300);
  std::set<std::string> names;
  int count = 0;
  for (int i = 0; i < 1000 && (count == 0 || static_cast<int>(names.size()) < count); ++i) {
    const json p = await(*page, "param");
    count = p["count"].get<int>();
    names.insert(p["name"].get<std::string>());
  }
  EXPECT_EQ(static_cast<int>(names.size()), kParamCount);
}

}  // namespace
}  // namespace swiftlet::ground
