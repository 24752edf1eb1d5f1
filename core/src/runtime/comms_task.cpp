#include "swiftlet/runtime/comms_task.h"

#include <cmath>

#include "swiftlet/text/text_writer.h"

namespace swiftlet {

CommsTask::CommsTask(const CommsTaskPorts& ports, const CommsTaskSettings& settings)
    : p_(ports), s_(settings), battery_(settings.battery) {}

bool CommsTask::disarmed() const {
  return p_.link.latest_telemetry().state == FlightState::kDisarmed;
}

void CommsTask::read_battery(std::uint64_t now_us) {
  if (p_.battery == nullptr || now_us < next_battery_us_) return;
  float mv = 0.0f;
  if (p_.battery->read_mv(mv)) battery_.update(mv, static_cast<float>(kBatteryPeriodUs) * 1e-6f);
  next_battery_us_ = now_us + kBatteryPeriodUs;
  announce_battery_level(now_us);
}

// Said once per change: the level itself is in every snapshot, so a text lost on the way costs
// only the words, not the warning.
void CommsTask::announce_battery_level(std::uint64_t now_us) {
  const BatteryLevel level = battery_.level();
  if (level == announced_level_) return;
  announced_level_ = level;
  char text[link::kMaxStatusText + 1];
  TextWriter w(text, sizeof text);
  const char* what = level == BatteryLevel::kCritical ? "battery critical: "
                     : level == BatteryLevel::kLow    ? "battery low: "
                                                      : "battery ok: ";
  w.put(what).put_fixed(battery_.cell_volts(), 2).put(" V per cell (");
  w.put_uint(static_cast<std::uint32_t>(battery_.cells())).put("S)");
  if (level == BatteryLevel::kCritical) w.put(" - land now");
  if (level == BatteryLevel::kLow) w.put(" - land soon");
  // syslog severities: 2 critical, 4 warning, 6 info
  const std::uint8_t severity = level == BatteryLevel::kCritical ? 2
                                : level == BatteryLevel::kLow    ? 4
                                                                 : 6;
  p_.link.announce(severity, text, now_us);
  p_.system.log(level == BatteryLevel::kOk ? hal::LogLevel::kInfo : hal::LogLevel::kWarning, text);
}

void CommsTask::stream_video(std::uint64_t now_us) {
  if (p_.video == nullptr) return;
  if (!s_.video_to.valid()) {
    const hal::Endpoint viewer = p_.link.video_destination();
    if (viewer.valid()) p_.video->set_destination({viewer.ipv4, video::kDefaultVideoPort});
  }
  p_.video->poll(static_cast<std::uint32_t>(now_us));
  char text[link::kMaxStatusText + 1];
  if (p_.video->take_rate_notice(text)) {
    const bool slow = p_.video->camera_rate().slow();
    p_.link.announce(slow ? 4 : 6, text, now_us);
    p_.system.log(slow ? hal::LogLevel::kWarning : hal::LogLevel::kInfo, text);
  }
}

// The newest published table: fs.timeout follows it into the link's pilot rule, and a change
// is saved once it has been still for kSaveAfterUs with the drone disarmed.
void CommsTask::follow_parameters(std::uint64_t now_us) {
  if (!p_.parameters.has_table()) return;
  const ParameterTable& table = p_.parameters.table();
  if (!seen_table_ || table.version() != table_version_) {
    p_.link.set_pilot_timeout_us(static_cast<std::uint64_t>(table.get(ParamId::kFsTimeout) * 1e6f));
    if (seen_table_) {  // the first table is what this run started with: nothing to save
      unsaved_ = true;
      changed_at_us_ = now_us;
    }
    seen_table_ = true;
    table_version_ = table.version();
  }
  if (unsaved_ && disarmed() && now_us - changed_at_us_ > kSaveAfterUs) {
    unsaved_ = !p_.storage.save_parameters(table);
    p_.system.log(unsaved_ ? hal::LogLevel::kError : hal::LogLevel::kInfo,
                  unsaved_ ? "parameters NOT saved" : "parameters saved");
    changed_at_us_ = now_us;  // a failed save is retried after kSaveAfterUs, not every step
  }
}

void CommsTask::follow_wake_source(std::uint64_t now_us) {
  const FlightTelemetry& t = p_.link.latest_telemetry();
  if (t.tick == 0) return;  // no snapshot from the control task yet
  if (!wake_reported_) {
    wake_reported_ = true;
    wake_ = t.loop.wake;
    char text[96];
    TextWriter(text).put("control loop woken by the ").put(to_string(wake_));
    p_.system.log(hal::LogLevel::kInfo, text);
    return;
  }
  if (t.loop.wake == wake_) return;
  wake_ = t.loop.wake;
  const char* text = wake_ == WakeSource::kTimer
                         ? "IMU data-ready stopped: the control loop runs on its timer"
                         : "control loop woken by the IMU data-ready";
  p_.link.announce(wake_ == WakeSource::kTimer ? 4 : 6, text, now_us);
  p_.system.log(wake_ == WakeSource::kTimer ? hal::LogLevel::kWarning : hal::LogLevel::kInfo, text);
}

void CommsTask::report_status() {
  const FlightTelemetry& t = p_.link.latest_telemetry();
  const link::DroneLinkStats& l = p_.link.stats();
  char text[320];
  TextWriter w(text);
  w.put(to_string(t.state)).put(" (arming: ").put(to_string(t.arm_refusal)).put("), loop ");
  w.put_fixed(t.loop.rate_hz, 1)
      .put(" Hz, jitter p99 ")
      .put_uint(t.loop.jitter_p99_us)
      .put(" us, overruns ");
  w.put_uint(t.loop.overruns).put(", woken by ").put(to_string(t.loop.wake));
  if (t.loop.sample_age_known) {
    w.put(", sample age p50 ")
        .put_uint(t.loop.sample_age_p50_us)
        .put(" p99 ")
        .put_uint(t.loop.sample_age_p99_us)
        .put(" us");
  }
  w.put(", IMU ").put(s_.imu_ok ? "ok" : "FAILED").put(", camera ").put(s_.camera_name);
  w.put(", battery ")
      .put_fixed(battery_.volts(), 2)
      .put(" V (")
      .put_uint(static_cast<std::uint32_t>(battery_.cells()));
  w.put(" cells), link received ").put_uint(l.received).put(" rejected ").put_uint(l.rejected);
  w.put(", video frames sent ").put_uint(p_.video != nullptr ? p_.video->stats().frames_sent : 0);
  p_.system.log(hal::LogLevel::kInfo, text);
}

void CommsTask::handle(const link::ConsoleLine& line) {
  switch (line.command) {
    case link::ConsoleCommand::kKey:
      if (!disarmed()) {
        p_.system.log(hal::LogLevel::kWarning, "key refused: disarm first");
        return;
      }
      if (!p_.storage.save_key(line.key)) {
        p_.system.log(hal::LogLevel::kError, "could not store the key");
        return;
      }
      p_.system.log(hal::LogLevel::kInfo, "link key stored; rebooting");
      p_.system.reboot();
      return;
    case link::ConsoleCommand::kStatus:
      report_status();
      return;
    case link::ConsoleCommand::kReboot:
      if (!disarmed()) {
        p_.system.log(hal::LogLevel::kWarning, "reboot refused: disarm first");
        return;
      }
      p_.system.reboot();
      return;
    case link::ConsoleCommand::kMalformed:
      p_.system.log(hal::LogLevel::kWarning, "usage: key <64 hex digits>");
      return;
    case link::ConsoleCommand::kUnknown:
      p_.system.log(hal::LogLevel::kWarning, "commands: key <64 hex digits> | status | reboot");
      return;
    case link::ConsoleCommand::kNone:
      return;
  }
}

void CommsTask::step(std::uint64_t now_us) {
  read_battery(now_us);
  link::PortReadings port;
  port.battery_v = battery_.volts();
  port.battery_cells = static_cast<std::uint8_t>(battery_.cells());
  port.battery_level = battery_.level();
  float height = NAN;
  if (p_.height == nullptr || !p_.height->read_m(height)) height = NAN;
  port.height_m = height;
  p_.link.poll(now_us, port);
  p_.parameters.poll();
  follow_wake_source(now_us);
  stream_video(now_us);
  p_.light.show(status_pattern(p_.link.latest_telemetry(), s_.imu_ok, battery_.low()),
                static_cast<std::uint32_t>(now_us / 1000));
  follow_parameters(now_us);
  link::ConsoleLine line;
  while (p_.console.pop(line)) handle(line);
}

}  // namespace swiftlet
