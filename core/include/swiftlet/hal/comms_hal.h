// The comms side's view of the board beside the network (hal/udp.h) and the camera
// (hal/camera.h): the battery pin, an optional height sensor, the status LED, persistent
// storage, and the system (log lines, reboot). The ESP32-S3 port implements them with ESP-IDF
// (ADC oneshot, GPIO, NVS, esp_restart, ESP_LOG); the simulator with its model and stderr.
#pragma once

#include <cstdint>

#include "swiftlet/flight/status_pattern.h"
#include "swiftlet/link/pairing.h"
#include "swiftlet/params/parameters.h"

namespace swiftlet::hal {

class BatterySensor {
 public:
  virtual bool read_mv(float& pin_mv) = 0;  // calibrated millivolts at the pin; false: no reading

 protected:
  ~BatterySensor() = default;
};

class HeightSensor {
 public:
  virtual bool read_m(float& height_m) = 0;  // above the ground; false: no reading

 protected:
  ~HeightSensor() = default;
};

class StatusLight {
 public:
  virtual void show(StatusPattern pattern, std::uint32_t now_ms) = 0;

 protected:
  ~StatusLight() = default;
};

class Storage {
 public:
  virtual bool save_key(const link::PairingKey& key) = 0;
  // The values for the next start (ParameterTable::stored).
  virtual bool save_parameters(const ParameterTable& table) = 0;

 protected:
  ~Storage() = default;
};

enum class LogLevel : std::uint8_t { kError, kWarning, kInfo };

class System {
 public:
  virtual void log(LogLevel level, const char* text) = 0;
  virtual void reboot() = 0;  // may return where a reboot means nothing (the simulator)

 protected:
  ~System() = default;
};

}  // namespace swiftlet::hal
