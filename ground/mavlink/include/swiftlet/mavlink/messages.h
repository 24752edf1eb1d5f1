// The MAVLink 2 messages Swiftlet's vehicle endpoint sends and accepts, as plain structs.
//
// Each struct lists its fields once, in wire order, in fields(): the order of
// message_definitions/v1.0/{minimal,common}.xml after MAVLink's stable sort by type size, then
// the extension fields in XML order (mavlink-devguide, guide/serialization.md). That one list
// drives the encoder, the decoder, the payload lengths and the CRC_EXTRA computed from the field
// names and types (codec.h), so the table cannot drift from the code; kCrcExtra is the value
// computed from the XML (mavlink/mavlink de1e078), and a test checks the two agree.
//
// Why by hand: no MAVLink library is packaged in Debian for C++ (the generated C headers are
// not, and may not be copied); the dozen messages a vehicle needs are small.
#pragma once

#include <array>
#include <cstdint>

namespace swiftlet::mavlink {

// Marks where a message's extension fields begin (MAVLink 2 only; not in CRC_EXTRA).
struct Extensions {};

struct Heartbeat {
  static constexpr std::uint32_t kId = 0;
  static constexpr const char* kName = "HEARTBEAT";
  static constexpr std::uint8_t kCrcExtra = 50;
  std::uint32_t custom_mode = 0;
  std::uint8_t type = 0, autopilot = 0, base_mode = 0, system_status = 0;
  std::uint8_t mavlink_version = 3;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("custom_mode", m.custom_mode);
    v("type", m.type);
    v("autopilot", m.autopilot);
    v("base_mode", m.base_mode);
    v("system_status", m.system_status);
    v("mavlink_version", m.mavlink_version);
  }
};

struct SysStatus {
  static constexpr std::uint32_t kId = 1;
  static constexpr const char* kName = "SYS_STATUS";
  static constexpr std::uint8_t kCrcExtra = 124;
  std::uint32_t sensors_present = 0, sensors_enabled = 0, sensors_health = 0;
  std::uint16_t load = 0, voltage_battery = 0;
  std::int16_t current_battery = -1;
  std::uint16_t drop_rate_comm = 0, errors_comm = 0;
  std::uint16_t errors_count1 = 0, errors_count2 = 0, errors_count3 = 0, errors_count4 = 0;
  std::int8_t battery_remaining = -1;
  std::uint32_t present_extended = 0, enabled_extended = 0, health_extended = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("onboard_control_sensors_present", m.sensors_present);
    v("onboard_control_sensors_enabled", m.sensors_enabled);
    v("onboard_control_sensors_health", m.sensors_health);
    v("load", m.load);
    v("voltage_battery", m.voltage_battery);
    v("current_battery", m.current_battery);
    v("drop_rate_comm", m.drop_rate_comm);
    v("errors_comm", m.errors_comm);
    v("errors_count1", m.errors_count1);
    v("errors_count2", m.errors_count2);
    v("errors_count3", m.errors_count3);
    v("errors_count4", m.errors_count4);
    v("battery_remaining", m.battery_remaining);
    v(Extensions{});
    v("onboard_control_sensors_present_extended", m.present_extended);
    v("onboard_control_sensors_enabled_extended", m.enabled_extended);
    v("onboard_control_sensors_health_extended", m.health_extended);
  }
};

struct SystemTime {
  static constexpr std::uint32_t kId = 2;
  static constexpr const char* kName = "SYSTEM_TIME";
  static constexpr std::uint8_t kCrcExtra = 137;
  std::uint64_t time_unix_usec = 0;
  std::uint32_t time_boot_ms = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("time_unix_usec", m.time_unix_usec);
    v("time_boot_ms", m.time_boot_ms);
  }
};

struct ParamRequestRead {
  static constexpr std::uint32_t kId = 20;
  static constexpr const char* kName = "PARAM_REQUEST_READ";
  static constexpr std::uint8_t kCrcExtra = 214;
  std::int16_t param_index = -1;
  std::uint8_t target_system = 0, target_component = 0;
  std::array<char, 16> param_id{};
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("param_index", m.param_index);
    v("target_system", m.target_system);
    v("target_component", m.target_component);
    v("param_id", m.param_id);
  }
};

struct ParamRequestList {
  static constexpr std::uint32_t kId = 21;
  static constexpr const char* kName = "PARAM_REQUEST_LIST";
  static constexpr std::uint8_t kCrcExtra = 159;
  std::uint8_t target_system = 0, target_component = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("target_system", m.target_system);
    v("target_component", m.target_component);
  }
};

struct ParamValue {
  static constexpr std::uint32_t kId = 22;
  static constexpr const char* kName = "PARAM_VALUE";
  static constexpr std::uint8_t kCrcExtra = 220;
  float param_value = 0.0f;
  std::uint16_t param_count = 0, param_index = 0;
  std::array<char, 16> param_id{};
  std::uint8_t param_type = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("param_value", m.param_value);
    v("param_count", m.param_count);
    v("param_index", m.param_index);
    v("param_id", m.param_id);
    v("param_type", m.param_type);
  }
};

struct ParamSet {
  static constexpr std::uint32_t kId = 23;
  static constexpr const char* kName = "PARAM_SET";
  static constexpr std::uint8_t kCrcExtra = 168;
  float param_value = 0.0f;
  std::uint8_t target_system = 0, target_component = 0;
  std::array<char, 16> param_id{};
  std::uint8_t param_type = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("param_value", m.param_value);
    v("target_system", m.target_system);
    v("target_component", m.target_component);
    v("param_id", m.param_id);
    v("param_type", m.param_type);
  }
};

struct Attitude {
  static constexpr std::uint32_t kId = 30;
  static constexpr const char* kName = "ATTITUDE";
  static constexpr std::uint8_t kCrcExtra = 39;
  std::uint32_t time_boot_ms = 0;
  float roll = 0, pitch = 0, yaw = 0, rollspeed = 0, pitchspeed = 0, yawspeed = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("time_boot_ms", m.time_boot_ms);
    v("roll", m.roll);
    v("pitch", m.pitch);
    v("yaw", m.yaw);
    v("rollspeed", m.rollspeed);
    v("pitchspeed", m.pitchspeed);
    v("yawspeed", m.yawspeed);
  }
};

struct AttitudeQuaternion {
  static constexpr std::uint32_t kId = 31;
  static constexpr const char* kName = "ATTITUDE_QUATERNION";
  static constexpr std::uint8_t kCrcExtra = 246;
  std::uint32_t time_boot_ms = 0;
  float q1 = 1, q2 = 0, q3 = 0, q4 = 0, rollspeed = 0, pitchspeed = 0, yawspeed = 0;
  std::array<float, 4> repr_offset_q{};
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("time_boot_ms", m.time_boot_ms);
    v("q1", m.q1);
    v("q2", m.q2);
    v("q3", m.q3);
    v("q4", m.q4);
    v("rollspeed", m.rollspeed);
    v("pitchspeed", m.pitchspeed);
    v("yawspeed", m.yawspeed);
    v(Extensions{});
    v("repr_offset_q", m.repr_offset_q);
  }
};

struct MissionRequestList {
  static constexpr std::uint32_t kId = 43;
  static constexpr const char* kName = "MISSION_REQUEST_LIST";
  static constexpr std::uint8_t kCrcExtra = 132;
  std::uint8_t target_system = 0, target_component = 0;
  std::uint8_t mission_type = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("target_system", m.target_system);
    v("target_component", m.target_component);
    v(Extensions{});
    v("mission_type", m.mission_type);
  }
};

struct MissionCount {
  static constexpr std::uint32_t kId = 44;
  static constexpr const char* kName = "MISSION_COUNT";
  static constexpr std::uint8_t kCrcExtra = 221;
  std::uint16_t count = 0;
  std::uint8_t target_system = 0, target_component = 0;
  std::uint8_t mission_type = 0;
  std::uint32_t opaque_id = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("count", m.count);
    v("target_system", m.target_system);
    v("target_component", m.target_component);
    v(Extensions{});
    v("mission_type", m.mission_type);
    v("opaque_id", m.opaque_id);
  }
};

struct MissionAck {
  static constexpr std::uint32_t kId = 47;
  static constexpr const char* kName = "MISSION_ACK";
  static constexpr std::uint8_t kCrcExtra = 153;
  std::uint8_t target_system = 0, target_component = 0, type = 0;
  std::uint8_t mission_type = 0;
  std::uint32_t opaque_id = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("target_system", m.target_system);
    v("target_component", m.target_component);
    v("type", m.type);
    v(Extensions{});
    v("mission_type", m.mission_type);
    v("opaque_id", m.opaque_id);
  }
};

struct ManualControl {
  static constexpr std::uint32_t kId = 69;
  static constexpr const char* kName = "MANUAL_CONTROL";
  static constexpr std::uint8_t kCrcExtra = 243;
  static constexpr std::int16_t kInvalid = 32767;  // INT16_MAX: "this axis is invalid"
  std::int16_t x = 0, y = 0, z = 0, r = 0;
  std::uint16_t buttons = 0;
  std::uint8_t target = 0;
  std::uint16_t buttons2 = 0;
  std::uint8_t enabled_extensions = 0;
  std::int16_t s = 0, t = 0, aux1 = 0, aux2 = 0, aux3 = 0, aux4 = 0, aux5 = 0, aux6 = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("x", m.x);
    v("y", m.y);
    v("z", m.z);
    v("r", m.r);
    v("buttons", m.buttons);
    v("target", m.target);
    v(Extensions{});
    v("buttons2", m.buttons2);
    v("enabled_extensions", m.enabled_extensions);
    v("s", m.s);
    v("t", m.t);
    v("aux1", m.aux1);
    v("aux2", m.aux2);
    v("aux3", m.aux3);
    v("aux4", m.aux4);
    v("aux5", m.aux5);
    v("aux6", m.aux6);
  }
};

struct VfrHud {
  static constexpr std::uint32_t kId = 74;
  static constexpr const char* kName = "VFR_HUD";
  static constexpr std::uint8_t kCrcExtra = 20;
  float airspeed = 0, groundspeed = 0, alt = 0, climb = 0;
  std::int16_t heading = 0;
  std::uint16_t throttle = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("airspeed", m.airspeed);
    v("groundspeed", m.groundspeed);
    v("alt", m.alt);
    v("climb", m.climb);
    v("heading", m.heading);
    v("throttle", m.throttle);
  }
};

struct CommandInt {
  static constexpr std::uint32_t kId = 75;
  static constexpr const char* kName = "COMMAND_INT";
  static constexpr std::uint8_t kCrcExtra = 158;
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0;
  std::int32_t x = 0, y = 0;
  float z = 0;
  std::uint16_t command = 0;
  std::uint8_t target_system = 0, target_component = 0, frame = 0, current = 0, autocontinue = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("param1", m.param1);
    v("param2", m.param2);
    v("param3", m.param3);
    v("param4", m.param4);
    v("x", m.x);
    v("y", m.y);
    v("z", m.z);
    v("command", m.command);
    v("target_system", m.target_system);
    v("target_component", m.target_component);
    v("frame", m.frame);
    v("current", m.current);
    v("autocontinue", m.autocontinue);
  }
};

struct CommandLong {
  static constexpr std::uint32_t kId = 76;
  static constexpr const char* kName = "COMMAND_LONG";
  static constexpr std::uint8_t kCrcExtra = 152;
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0, param5 = 0, param6 = 0, param7 = 0;
  std::uint16_t command = 0;
  std::uint8_t target_system = 0, target_component = 0, confirmation = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("param1", m.param1);
    v("param2", m.param2);
    v("param3", m.param3);
    v("param4", m.param4);
    v("param5", m.param5);
    v("param6", m.param6);
    v("param7", m.param7);
    v("command", m.command);
    v("target_system", m.target_system);
    v("target_component", m.target_component);
    v("confirmation", m.confirmation);
  }
};

struct CommandAck {
  static constexpr std::uint32_t kId = 77;
  static constexpr const char* kName = "COMMAND_ACK";
  static constexpr std::uint8_t kCrcExtra = 143;
  std::uint16_t command = 0;
  std::uint8_t result = 0;
  std::uint8_t progress = 0;
  std::int32_t result_param2 = 0;
  std::uint8_t target_system = 0, target_component = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("command", m.command);
    v("result", m.result);
    v(Extensions{});
    v("progress", m.progress);
    v("result_param2", m.result_param2);
    v("target_system", m.target_system);
    v("target_component", m.target_component);
  }
};

struct HighresImu {
  static constexpr std::uint32_t kId = 105;
  static constexpr const char* kName = "HIGHRES_IMU";
  static constexpr std::uint8_t kCrcExtra = 93;
  std::uint64_t time_usec = 0;
  float xacc = 0, yacc = 0, zacc = 0, xgyro = 0, ygyro = 0, zgyro = 0, xmag = 0, ymag = 0, zmag = 0;
  float abs_pressure = 0, diff_pressure = 0, pressure_alt = 0, temperature = 0;
  std::uint16_t fields_updated = 0;
  std::uint8_t id = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("time_usec", m.time_usec);
    v("xacc", m.xacc);
    v("yacc", m.yacc);
    v("zacc", m.zacc);
    v("xgyro", m.xgyro);
    v("ygyro", m.ygyro);
    v("zgyro", m.zgyro);
    v("xmag", m.xmag);
    v("ymag", m.ymag);
    v("zmag", m.zmag);
    v("abs_pressure", m.abs_pressure);
    v("diff_pressure", m.diff_pressure);
    v("pressure_alt", m.pressure_alt);
    v("temperature", m.temperature);
    v("fields_updated", m.fields_updated);
    v(Extensions{});
    v("id", m.id);
  }
};

struct Altitude {
  static constexpr std::uint32_t kId = 141;
  static constexpr const char* kName = "ALTITUDE";
  static constexpr std::uint8_t kCrcExtra = 47;
  std::uint64_t time_usec = 0;
  float altitude_monotonic = 0, altitude_amsl = 0, altitude_local = 0, altitude_relative = 0;
  float altitude_terrain = 0, bottom_clearance = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("time_usec", m.time_usec);
    v("altitude_monotonic", m.altitude_monotonic);
    v("altitude_amsl", m.altitude_amsl);
    v("altitude_local", m.altitude_local);
    v("altitude_relative", m.altitude_relative);
    v("altitude_terrain", m.altitude_terrain);
    v("bottom_clearance", m.bottom_clearance);
  }
};

struct BatteryStatus {
  static constexpr std::uint32_t kId = 147;
  static constexpr const char* kName = "BATTERY_STATUS";
  static constexpr std::uint8_t kCrcExtra = 154;
  std::int32_t current_consumed = -1, energy_consumed = -1;
  std::int16_t temperature = 32767;  // INT16_MAX: unknown
  std::array<std::uint16_t, 10> voltages{};
  std::int16_t current_battery = -1;
  std::uint8_t id = 0, battery_function = 0, type = 0;
  std::int8_t battery_remaining = -1;
  std::int32_t time_remaining = 0;
  std::uint8_t charge_state = 0;
  std::array<std::uint16_t, 4> voltages_ext{};
  std::uint8_t mode = 0;
  std::uint32_t fault_bitmask = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("current_consumed", m.current_consumed);
    v("energy_consumed", m.energy_consumed);
    v("temperature", m.temperature);
    v("voltages", m.voltages);
    v("current_battery", m.current_battery);
    v("id", m.id);
    v("battery_function", m.battery_function);
    v("type", m.type);
    v("battery_remaining", m.battery_remaining);
    v(Extensions{});
    v("time_remaining", m.time_remaining);
    v("charge_state", m.charge_state);
    v("voltages_ext", m.voltages_ext);
    v("mode", m.mode);
    v("fault_bitmask", m.fault_bitmask);
  }
};

struct AutopilotVersion {
  static constexpr std::uint32_t kId = 148;
  static constexpr const char* kName = "AUTOPILOT_VERSION";
  static constexpr std::uint8_t kCrcExtra = 178;
  std::uint64_t capabilities = 0, uid = 0;
  std::uint32_t flight_sw_version = 0, middleware_sw_version = 0, os_sw_version = 0,
                board_version = 0;
  std::uint16_t vendor_id = 0, product_id = 0;
  std::array<std::uint8_t, 8> flight_custom_version{}, middleware_custom_version{},
      os_custom_version{};
  std::array<std::uint8_t, 18> uid2{};
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("capabilities", m.capabilities);
    v("uid", m.uid);
    v("flight_sw_version", m.flight_sw_version);
    v("middleware_sw_version", m.middleware_sw_version);
    v("os_sw_version", m.os_sw_version);
    v("board_version", m.board_version);
    v("vendor_id", m.vendor_id);
    v("product_id", m.product_id);
    v("flight_custom_version", m.flight_custom_version);
    v("middleware_custom_version", m.middleware_custom_version);
    v("os_custom_version", m.os_custom_version);
    v(Extensions{});
    v("uid2", m.uid2);
  }
};

struct MessageInterval {
  static constexpr std::uint32_t kId = 244;
  static constexpr const char* kName = "MESSAGE_INTERVAL";
  static constexpr std::uint8_t kCrcExtra = 95;
  std::int32_t interval_us = 0;
  std::uint16_t message_id = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("interval_us", m.interval_us);
    v("message_id", m.message_id);
  }
};

struct StatusText {
  static constexpr std::uint32_t kId = 253;
  static constexpr const char* kName = "STATUSTEXT";
  static constexpr std::uint8_t kCrcExtra = 83;
  std::uint8_t severity = 6;
  std::array<char, 50> text{};  // not NUL-terminated when all 50 are used
  std::uint16_t id = 0;
  std::uint8_t chunk_seq = 0;
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("severity", m.severity);
    v("text", m.text);
    v(Extensions{});
    v("id", m.id);
    v("chunk_seq", m.chunk_seq);
  }
};

struct ProtocolVersion {
  static constexpr std::uint32_t kId = 300;
  static constexpr const char* kName = "PROTOCOL_VERSION";
  static constexpr std::uint8_t kCrcExtra = 217;
  std::uint16_t version = 200, min_version = 200, max_version = 200;
  std::array<std::uint8_t, 8> spec_version_hash{}, library_version_hash{};
  template <class M, class V>
  static void fields(M& m, V&& v) {
    v("version", m.version);
    v("min_version", m.min_version);
    v("max_version", m.max_version);
    v("spec_version_hash", m.spec_version_hash);
    v("library_version_hash", m.library_version_hash);
  }
};

// Every message the codec knows, for the parser's table (CRC_EXTRA and lengths by id).
template <class... M>
struct MessageList {};
using KnownMessages =
    MessageList<Heartbeat, SysStatus, SystemTime, ParamRequestRead, ParamRequestList, ParamValue,
                ParamSet, Attitude, AttitudeQuaternion, MissionRequestList, MissionCount,
                MissionAck, ManualControl, VfrHud, CommandInt, CommandLong, CommandAck, HighresImu,
                Altitude, BatteryStatus, AutopilotVersion, MessageInterval, StatusText,
                ProtocolVersion>;

}  // namespace swiftlet::mavlink
