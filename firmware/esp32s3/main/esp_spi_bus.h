// hal::RegisterBus on the ESP-IDF SPI master driver (driver/spi_master.h), for the ICM-42688-P:
// register reads set bit 7 of the address (the chip's SPI protocol), mode 0, 10 MHz (the chip
// allows 24 MHz), polling transactions (a 15-byte burst takes ~12 us).
#pragma once

#include "driver/spi_master.h"
#include "swiftlet/hal/register_bus.h"

namespace swiftlet::firmware {

class EspSpiBus final : public hal::RegisterBus {
 public:
  esp_err_t open(int sclk, int mosi, int miso, int cs);
  bool write_register(std::uint8_t reg, std::uint8_t value) override;
  bool read_registers(std::uint8_t reg, std::uint8_t* out, std::size_t n) override;
  void delay_ms(std::uint32_t ms) override;

 private:
  spi_device_handle_t device_ = nullptr;
};

}  // namespace swiftlet::firmware
