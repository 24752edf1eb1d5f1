#include "esp_spi_bus.h"

#include "esp_delay.h"

namespace swiftlet::firmware {

namespace {
constexpr std::uint8_t kReadBit = 0x80;
}

esp_err_t EspSpiBus::open(int sclk, int mosi, int miso, int cs) {
  spi_bus_config_t bus{};
  bus.sclk_io_num = sclk;
  bus.mosi_io_num = mosi;
  bus.miso_io_num = miso;
  bus.quadwp_io_num = -1;
  bus.quadhd_io_num = -1;
  bus.max_transfer_sz = 32;
  esp_err_t e = spi_bus_initialize(SPI2_HOST, &bus, SPI_DMA_DISABLED);
  if (e != ESP_OK) return e;
  spi_device_interface_config_t dev{};
  dev.address_bits = 8;  // the register address (with the read bit) goes in the address phase
  dev.mode = 0;
  dev.clock_speed_hz = 10'000'000;
  dev.spics_io_num = cs;
  dev.queue_size = 1;
  dev.flags = SPI_DEVICE_HALFDUPLEX;  // address out, then data in
  return spi_bus_add_device(SPI2_HOST, &dev, &device_);
}

bool EspSpiBus::write_register(std::uint8_t reg, std::uint8_t value) {
  spi_transaction_t t{};
  t.addr = reg;
  t.length = 8;
  t.tx_buffer = &value;
  return spi_device_polling_transmit(device_, &t) == ESP_OK;
}

bool EspSpiBus::read_registers(std::uint8_t reg, std::uint8_t* out, std::size_t n) {
  spi_transaction_t t{};
  t.addr = static_cast<std::uint8_t>(reg | kReadBit);
  t.rxlength = n * 8;
  t.rx_buffer = out;
  return spi_device_polling_transmit(device_, &t) == ESP_OK;
}

void EspSpiBus::delay_ms(std::uint32_t ms) { delay_at_least_ms(ms); }

}  // namespace swiftlet::firmware
