// RegisterBus: a chip's registers behind a bus (I2C on the ESP32-S3's i2c_master driver; a
// register-level fake in the tests). The drivers in core/drivers speak only this, so the
// register sequences and scaling are tested on the host.
#pragma once

#include <cstddef>
#include <cstdint>

namespace swiftlet::hal {

class RegisterBus {
 public:
  // False when the chip did not answer (NACK, time-out).
  virtual bool write_register(std::uint8_t reg, std::uint8_t value) = 0;
  // Reads `n` consecutive registers from `reg` in one transaction (a burst).
  virtual bool read_registers(std::uint8_t reg, std::uint8_t* out, std::size_t n) = 0;
  // Waits at least `ms` milliseconds (start-up only: reset and calibration, never in flight).
  virtual void delay_ms(std::uint32_t ms) = 0;

 protected:
  ~RegisterBus() = default;
};

}  // namespace swiftlet::hal
