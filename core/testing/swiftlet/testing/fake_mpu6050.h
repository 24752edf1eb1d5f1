// A register-level fake of the MPU-6050, built from its register map (RM-MPU-6000A-00 rev 4.2):
// 128 registers with their reset values (0x00, PWR_MGMT_1 0x40, WHO_AM_I 0x68), DEVICE_RESET
// that restores them and clears itself, the 100 ms during which a resetting chip does not
// answer, sleep (data registers frozen at zero), and data registers computed from a physical
// state (chip-frame rate and specific force) with the full-scale range the registers select,
// saturating at the 16-bit limits. The driver's delays advance the fake's clock.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "swiftlet/drivers/mpu6050_registers.h"
#include "swiftlet/hal/register_bus.h"
#include "swiftlet/testing/fake_chip_clock.h"

namespace swiftlet::testing {

class FakeMpu6050 final : public hal::RegisterBus {
 public:
  // Physical state in the chip's own axes.
  float gyro_dps[3] = {0, 0, 0};
  float accel_g[3] = {0, 0, 1};  // flat, component side up: +1 g on Z
  float temperature_c = 25.0f;
  std::uint8_t who_am_i = mpu6050::kWhoAmIValue;
  bool unplugged = false;
  int fail_reads_after = -1;             // >= 0: reads fail once this many more have succeeded
  std::uint8_t ignore_writes_to = 0xFF;  // a register that does not take writes (a broken chip)
  // Called before each burst read of the data registers (tests vary the state per sample).
  void (*before_sample)(FakeMpu6050&) = nullptr;

  std::uint64_t now_ms = 0;
  // Register of each write, in order (the first 64; fixed storage, so the embedded self-test
  // can use the fake without a heap).
  std::array<std::uint8_t, 64> written{};
  std::size_t write_count = 0;

  FakeMpu6050() { reset_registers(); }

  std::uint8_t reg(std::uint8_t r) const { return regs_[r & 0x7F]; }

  bool write_register(std::uint8_t r, std::uint8_t value) override {
    if (!answering()) return false;
    if (write_count < written.size()) written[write_count] = r;
    ++write_count;
    if (r == ignore_writes_to) return true;
    if (r == mpu6050::kPwrMgmt1 && (value & mpu6050::kDeviceReset) != 0) {
      reset_registers();
      reset_until_ms_ = now_ms + mpu6050::kResetWaitMs;
      return true;
    }
    if (r == mpu6050::kSignalPathReset) return true;    // self-clearing, nothing kept
    if (r < 0x3B || r > 0x60) regs_[r & 0x7F] = value;  // the data registers are read-only
    return true;
  }

  bool read_registers(std::uint8_t r, std::uint8_t* out, std::size_t n) override {
    if (!answering()) return false;
    if (fail_reads_after == 0) return false;
    if (fail_reads_after > 0) --fail_reads_after;
    if (r <= mpu6050::kAccelXoutH + 13 && r + n > mpu6050::kAccelXoutH) {
      if (before_sample != nullptr) before_sample(*this);
      latch_sample();
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = (r + i) & 0x7F;
      out[i] = at == mpu6050::kWhoAmI ? who_am_i : regs_[at];
    }
    return true;
  }

  void delay_ms(std::uint32_t ms) override { now_ms += ms; }

 private:
  bool answering() const { return !unplugged && now_ms >= reset_until_ms_; }

  void reset_registers() {
    std::fill(std::begin(regs_), std::end(regs_), 0);
    regs_[mpu6050::kPwrMgmt1] = mpu6050::kPwrMgmt1Reset;
  }

  static std::int16_t saturate(float v) {
    const float r = std::round(v);
    return static_cast<std::int16_t>(std::clamp(r, -32768.0f, 32767.0f));
  }
  void put(std::uint8_t r, std::int16_t v) {
    regs_[r] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(v) >> 8);
    regs_[r + 1] = static_cast<std::uint8_t>(v & 0xFF);
  }
  // The user-facing data registers: zero while asleep [RM 4.28], else the state at the
  // selected full-scale range [RM 4.4, 4.5; PS 6.1, 6.2].
  void latch_sample() {
    const bool asleep = (regs_[mpu6050::kPwrMgmt1] & mpu6050::kSleep) != 0;
    static constexpr float kGyroLsb[4] = {131.0f, 65.5f, 32.8f, 16.4f};
    static constexpr float kAccelLsb[4] = {16384.0f, 8192.0f, 4096.0f, 2048.0f};
    const float g_lsb = kGyroLsb[(regs_[mpu6050::kGyroConfig] >> 3) & 3];
    const float a_lsb = kAccelLsb[(regs_[mpu6050::kAccelConfig] >> 3) & 3];
    for (int i = 0; i < 3; ++i) {
      put(static_cast<std::uint8_t>(mpu6050::kAccelXoutH + 2 * i),
          asleep ? 0 : saturate(accel_g[i] * a_lsb));
      put(static_cast<std::uint8_t>(mpu6050::kAccelXoutH + 8 + 2 * i),
          asleep ? 0 : saturate(gyro_dps[i] * g_lsb));
    }
    put(mpu6050::kAccelXoutH + 6,
        asleep ? 0
               : saturate((temperature_c - mpu6050::kTempOffsetDegC) * mpu6050::kTempLsbPerDegC));
  }

  std::uint8_t regs_[128] = {};
  std::uint64_t reset_until_ms_ = 0;
};

using FakeMpu6050Clock = FakeChipClock<FakeMpu6050>;

}  // namespace swiftlet::testing
