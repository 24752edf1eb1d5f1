// CommsTask: the body of the drone's communication task -- core 0 on the ESP32-S3
// (firmware/esp32s3/main/comms_task.cpp), the comms thread of `swiftlet sim`. The platform calls
// step() about every millisecond; one step:
//
//   battery     read the pin at 10 Hz, filtered by BatteryMonitor; its level goes out in every
//               telemetry snapshot, and a change of level is announced to every ground program
//   link        DroneLink::poll: commands in, telemetry out at its rate, heartbeats, texts
//   parameters  ParameterService::poll: answers, names resolved, writes forwarded to control
//   video       VideoStreamer::poll towards the ground station (a bounded number of chunks)
//   LED         the pattern for the state (flight/status_pattern.h)
//   storage     changed parameters saved once the drone is disarmed and they have been still
//               for kSaveAfterUs (flash writes stall the cache: never while armed)
//   console     `key`, `status`, `reboot` lines from the serial console
//   wake-up     says which clock wakes the control loop, and announces a fall-back from the
//               IMU's data-ready to the timer (timing/wake_supervisor.h)
#pragma once

#include <cstdint>

#include "swiftlet/drivers/battery_monitor.h"
#include "swiftlet/exchange/spsc_queue.h"
#include "swiftlet/hal/comms_hal.h"
#include "swiftlet/link/drone_link.h"
#include "swiftlet/link/pairing.h"
#include "swiftlet/params/parameter_service.h"
#include "swiftlet/video/video_streamer.h"

namespace swiftlet {

using ConsoleQueue = SpscQueue<link::ConsoleLine, 4>;

struct CommsTaskPorts {
  link::DroneLink& link;
  ParameterService& parameters;
  video::VideoStreamer* video = nullptr;  // nullptr: no camera
  hal::BatterySensor* battery = nullptr;  // nullptr: not measured
  hal::HeightSensor* height = nullptr;    // nullptr: none fitted
  hal::StatusLight& light;
  hal::Storage& storage;
  hal::System& system;
  ConsoleQueue& console;
};

struct CommsTaskSettings {
  BatteryMonitorSettings battery;
  bool imu_ok = true;  // the IMU started (the LED shows a fault otherwise)
  const char* camera_name = "none";
  // Where video goes; invalid: the link's ground station (DroneLink::video_destination) at
  // video::kDefaultVideoPort.
  hal::Endpoint video_to;
};

class CommsTask {
 public:
  static constexpr std::uint64_t kBatteryPeriodUs = 100'000;
  static constexpr std::uint64_t kSaveAfterUs = 3'000'000;

  CommsTask(const CommsTaskPorts& ports, const CommsTaskSettings& settings);

  void step(std::uint64_t now_us);

  const BatteryMonitor& battery() const { return battery_; }
  bool parameters_unsaved() const { return unsaved_; }

 private:
  void read_battery(std::uint64_t now_us);
  void announce_battery_level(std::uint64_t now_us);
  void stream_video(std::uint64_t now_us);
  void follow_parameters(std::uint64_t now_us);
  void handle(const link::ConsoleLine& line);
  void report_status();
  void follow_wake_source(std::uint64_t now_us);
  bool disarmed() const;

  CommsTaskPorts p_;
  CommsTaskSettings s_;
  BatteryMonitor battery_;
  std::uint64_t next_battery_us_ = 0;
  BatteryLevel announced_level_ = BatteryLevel::kOk;
  bool seen_table_ = false;
  std::uint32_t table_version_ = 0;
  bool unsaved_ = false;
  std::uint64_t changed_at_us_ = 0;
  bool wake_reported_ = false;
  WakeSource wake_ = WakeSource::kTimer;
};

}  // namespace swiftlet
