// The flight core's whole view of the world: an IMU, four motors and a monotonic clock.
// The ESP32-S3 port (firmware/esp32s3) and the simulator (sim/) each implement these three;
// nothing in core/ knows which one it runs on.
#pragma once

#include <cstdint>

#include "swiftlet/hal/imu_sample.h"
#include "swiftlet/hal/motor_outputs.h"

namespace swiftlet::hal {

class Imu {
 public:
  // Fills `out` with the newest sample; false when none could be read (out.healthy = false).
  virtual bool read(ImuSample& out) = 0;

 protected:
  ~Imu() = default;
};

class Motors {
 public:
  virtual void write(const MotorOutputs& outputs) = 0;

 protected:
  ~Motors() = default;
};

class Clock {
 public:
  virtual std::uint64_t now_us() const = 0;  // monotonic microseconds

 protected:
  ~Clock() = default;
};

}  // namespace swiftlet::hal
