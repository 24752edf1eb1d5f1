// A register-level fake of the ICM-42688-P (user bank 0), from DS-000347 rev 1.2's register
// map: WHO_AM_I 0x47, SOFT_RESET_CONFIG that restores the reset values, sensors off until
// PWR_MGMT0 turns them on (data registers then read -32768, "no data"), and data registers
// computed from a physical state at the range GYRO_CONFIG0 / ACCEL_CONFIG0 select. Its clock is
// advanced by the driver's delays (FakeIcm42688Clock below).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "swiftlet/drivers/icm42688_registers.h"
#include "swiftlet/hal/register_bus.h"
#include "swiftlet/testing/fake_chip_clock.h"

namespace swiftlet::testing {

class FakeIcm42688 final : public hal::RegisterBus {
 public:
  float gyro_dps[3] = {0, 0, 0};
  float accel_g[3] = {0, 0, 1};
  float temperature_c = 25.0f;
  std::uint8_t who_am_i = icm42688::kWhoAmIValue;
  bool unplugged = false;
  std::uint64_t now_ms = 0;
  int resets = 0;

  FakeIcm42688() { reset_registers(); }
  std::uint8_t reg(std::uint8_t r) const { return regs_[r & 0x7F]; }

  bool write_register(std::uint8_t r, std::uint8_t value) override {
    if (unplugged) return false;
    if (r == icm42688::kDeviceConfig && (value & icm42688::kSoftReset) != 0) {
      reset_registers();
      ++resets;
      return true;
    }
    if (r >= icm42688::kTempData1 && r < icm42688::kTempData1 + icm42688::kBurstLength)
      return true;  // read-only
    regs_[r & 0x7F] = value;
    return true;
  }

  bool read_registers(std::uint8_t r, std::uint8_t* out, std::size_t n) override {
    if (unplugged) return false;
    latch_sample();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = (r + i) & 0x7F;
      out[i] = at == icm42688::kWhoAmI ? who_am_i : regs_[at];
    }
    return true;
  }

  void delay_ms(std::uint32_t ms) override { now_ms += ms; }

 private:
  void reset_registers() {
    std::fill(std::begin(regs_), std::end(regs_), 0);
    regs_[icm42688::kGyroConfig0] = icm42688::kOdr1kHz;   // reset values: ±2000 deg/s, 1 kHz
    regs_[icm42688::kAccelConfig0] = icm42688::kOdr1kHz;  // and ±16 g, 1 kHz
  }
  void put(std::size_t at, float v) {
    const auto w = static_cast<std::int16_t>(std::clamp(std::round(v), -32767.0f, 32767.0f));
    regs_[at] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(w) >> 8);
    regs_[at + 1] = static_cast<std::uint8_t>(w & 0xFF);
  }
  void latch_sample() {
    const std::size_t base = icm42688::kTempData1;
    const bool gyro_on = (regs_[icm42688::kPwrMgmt0] & 0x0C) == 0x0C;
    const bool accel_on = (regs_[icm42688::kPwrMgmt0] & 0x03) == 0x03;
    static constexpr float kGyroLsb[4] = {16.4f, 32.8f, 65.5f, 131.0f};
    static constexpr float kAccelLsb[4] = {2048.0f, 4096.0f, 8192.0f, 16384.0f};
    const float g = kGyroLsb[(regs_[icm42688::kGyroConfig0] >> 5) & 3];
    const float a = kAccelLsb[(regs_[icm42688::kAccelConfig0] >> 5) & 3];
    put(base, (temperature_c - icm42688::kTempOffsetDegC) * icm42688::kTempLsbPerDegC);
    for (std::size_t i = 0; i < 3; ++i) {
      if (accel_on)
        put(base + 2 + 2 * i, accel_g[i] * a);
      else
        regs_[base + 2 + 2 * i] = 0x80, regs_[base + 3 + 2 * i] = 0x00;  // -32768: no data
      if (gyro_on)
        put(base + 8 + 2 * i, gyro_dps[i] * g);
      else
        regs_[base + 8 + 2 * i] = 0x80, regs_[base + 9 + 2 * i] = 0x00;
    }
  }
  std::uint8_t regs_[128] = {};
};

using FakeIcm42688Clock = FakeChipClock<FakeIcm42688>;

}  // namespace swiftlet::testing
