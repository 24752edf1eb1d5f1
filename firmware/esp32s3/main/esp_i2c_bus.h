// hal::RegisterBus on the ESP-IDF i2c_master driver (driver/i2c_master.h, ESP-IDF v5.2+).
#pragma once

#include "driver/i2c_master.h"
#include "swiftlet/hal/register_bus.h"

namespace swiftlet::firmware {

class EspI2cBus final : public hal::RegisterBus {
 public:
  esp_err_t open(int sda, int scl, std::uint8_t address, unsigned clock_hz);
  bool write_register(std::uint8_t reg, std::uint8_t value) override;
  bool read_registers(std::uint8_t reg, std::uint8_t* out, std::size_t n) override;
  void delay_ms(std::uint32_t ms) override;

 private:
  i2c_master_bus_handle_t bus_ = nullptr;
  i2c_master_dev_handle_t device_ = nullptr;
};

}  // namespace swiftlet::firmware
