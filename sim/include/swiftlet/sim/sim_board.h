// SimBoard: the comms side's HAL (hal/comms_hal.h) for `swiftlet sim`. The battery pin and the
// height sensor read the model through a triple buffer the control thread fills each tick (the
// model belongs to the control thread); the LED shows nothing, storage keeps nothing (each run
// starts from its vehicle file), and the log goes to a callback (stderr by default).
#pragma once

#include <cstdint>
#include <functional>

#include "swiftlet/exchange/triple_buffer.h"
#include "swiftlet/hal/comms_hal.h"

namespace swiftlet::sim {

struct BoardReadings {
  float battery_v = 0.0f;
  float height_m = 0.0f;
};

class SimBoard final : public hal::BatterySensor,
                       public hal::HeightSensor,
                       public hal::StatusLight,
                       public hal::Storage,
                       public hal::System {
 public:
  using LogSink = std::function<void(hal::LogLevel, const char*)>;
  explicit SimBoard(LogSink log = {});

  // Control thread: the model's battery voltage and height after a tick.
  void publish(const BoardReadings& r) { readings_.write(r); }

  bool read_mv(float& pin_mv) override;  // the pin sees the battery 1:1 (BatteryMonitor divider 1)
  bool read_m(float& height_m) override;
  void show(StatusPattern, std::uint32_t) override {}
  bool save_key(const link::PairingKey&) override { return false; }  // the key file is the host's
  bool save_parameters(const ParameterTable&) override { return true; }
  void log(hal::LogLevel level, const char* text) override { log_(level, text); }
  void reboot() override;

 private:
  void refresh();

  LogSink log_;
  TripleBuffer<BoardReadings> readings_;
  BoardReadings latest_;
};

}  // namespace swiftlet::sim
