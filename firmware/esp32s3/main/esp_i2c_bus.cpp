#include "esp_i2c_bus.h"

#include "esp_delay.h"

namespace swiftlet::firmware {

namespace {
// A 14-byte burst at 400 kHz takes ~0.45 ms; 2 ms means the chip or the bus is stuck, and the
// control tick (2.5 ms) goes on with an unhealthy sample rather than waiting.
constexpr int kTimeoutMs = 2;
}  // namespace

esp_err_t EspI2cBus::open(int sda, int scl, std::uint8_t address, unsigned clock_hz) {
  i2c_master_bus_config_t bus{};
  bus.i2c_port = -1;  // any free controller
  bus.sda_io_num = static_cast<gpio_num_t>(sda);
  bus.scl_io_num = static_cast<gpio_num_t>(scl);
  bus.clk_source = I2C_CLK_SRC_DEFAULT;
  bus.glitch_ignore_cnt = 7;
  bus.flags.enable_internal_pullup = true;  // weak: breakouts carry their own 4.7k pull-ups
  esp_err_t e = i2c_new_master_bus(&bus, &bus_);
  if (e != ESP_OK) return e;
  i2c_device_config_t dev{};
  dev.dev_addr_length = I2C_ADDR_BIT_LEN_7;
  dev.device_address = address;
  dev.scl_speed_hz = clock_hz;
  return i2c_master_bus_add_device(bus_, &dev, &device_);
}

bool EspI2cBus::write_register(std::uint8_t reg, std::uint8_t value) {
  const std::uint8_t bytes[2] = {reg, value};
  return i2c_master_transmit(device_, bytes, sizeof bytes, kTimeoutMs) == ESP_OK;
}

bool EspI2cBus::read_registers(std::uint8_t reg, std::uint8_t* out, std::size_t n) {
  return i2c_master_transmit_receive(device_, &reg, 1, out, n, kTimeoutMs) == ESP_OK;
}

void EspI2cBus::delay_ms(std::uint32_t ms) { delay_at_least_ms(ms); }

}  // namespace swiftlet::firmware
