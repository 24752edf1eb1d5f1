#include "swiftlet/drivers/mpu6050.h"

#include <cmath>

#include "swiftlet/drivers/mpu6050_registers.h"
#include "swiftlet/math/angle.h"

namespace swiftlet {

namespace reg = mpu6050;

float gyro_lsb_per_dps(GyroRange r) {
  switch (r) {
    case GyroRange::k250dps:
      return 131.0f;
    case GyroRange::k500dps:
      return 65.5f;
    case GyroRange::k1000dps:
      return 32.8f;
    case GyroRange::k2000dps:
      return 16.4f;
  }
  return 16.4f;
}

float accel_lsb_per_g(AccelRange r) {
  switch (r) {
    case AccelRange::k2g:
      return 16384.0f;
    case AccelRange::k4g:
      return 8192.0f;
    case AccelRange::k8g:
      return 4096.0f;
    case AccelRange::k16g:
      return 2048.0f;
  }
  return 2048.0f;
}

std::uint8_t sample_rate_divider(GyroLowPass lp, float rate_hz, float& actual_hz) {
  const float output_hz = lp == GyroLowPass::k256Hz ? 8000.0f : 1000.0f;
  float div = rate_hz > 0.0f ? std::round(output_hz / rate_hz) - 1.0f : 0.0f;
  div = div < 0.0f ? 0.0f : (div > 255.0f ? 255.0f : div);
  actual_hz = output_hz / (1.0f + div);
  return static_cast<std::uint8_t>(div);
}

bool sample_at_control_rate(Mpu6050Settings& s, float rate_hz) {
  if (!(rate_hz > 0.0f)) return false;
  for (GyroLowPass lp : {s.low_pass, GyroLowPass::k256Hz}) {
    float actual = 0.0f;
    sample_rate_divider(lp, rate_hz, actual);
    if (std::fabs(actual - rate_hz) <= 0.005f * rate_hz) {
      s.low_pass = lp;
      s.sample_rate_hz = rate_hz;
      return true;
    }
  }
  return false;
}

RawInertial parse_mpu6050_burst(const std::uint8_t b[14]) {
  RawInertial r;
  for (int i = 0; i < 3; ++i) r.accel[i] = big_endian_word(b, 2 * i);
  r.temperature = big_endian_word(b, 6);
  for (int i = 0; i < 3; ++i) r.gyro[i] = big_endian_word(b, 8 + 2 * i);
  return r;
}

Mpu6050::Mpu6050(hal::RegisterBus& bus, const hal::Clock& clock, const Mpu6050Settings& settings)
    : RegisterImu(bus, clock, settings), s_(settings) {}

ImuStatus Mpu6050::init() {
  set_ready(false);
  if (!is_valid(s_.remap)) return ImuStatus::kConfigMismatch;
  if (!bus_.read_registers(reg::kWhoAmI, &identity_, 1)) return ImuStatus::kNoAnswer;
  if (identity_ != reg::kWhoAmIValue) return ImuStatus::kWrongIdentity;
  // Reset, then reset the signal paths, as the register map's reset procedure asks [RM 4.28].
  if (!bus_.write_register(reg::kPwrMgmt1, reg::kDeviceReset)) return ImuStatus::kNoAnswer;
  bus_.delay_ms(reg::kResetWaitMs);
  if (!bus_.write_register(reg::kSignalPathReset, reg::kSignalPathResetAll))
    return ImuStatus::kNoAnswer;
  bus_.delay_ms(reg::kResetWaitMs);
  float actual = 0.0f;
  const std::uint8_t div = sample_rate_divider(s_.low_pass, s_.sample_rate_hz, actual);
  const struct {
    std::uint8_t reg, value;
  } writes[] = {
      {reg::kPwrMgmt1, reg::kClockPllGyroX},  // awake, PLL clock
      {reg::kPwrMgmt2, 0x00},                 // every axis on
      {reg::kConfig, static_cast<std::uint8_t>(s_.low_pass)},
      {reg::kSmplrtDiv, div},
      {reg::kGyroConfig, static_cast<std::uint8_t>(static_cast<std::uint8_t>(s_.gyro_range) << 3)},
      {reg::kAccelConfig,
       static_cast<std::uint8_t>(static_cast<std::uint8_t>(s_.accel_range) << 3)},
      {reg::kIntPinCfg, reg::kIntPinPulseActiveHigh},
      {reg::kIntEnable, reg::kDataReadyEnable},
  };
  for (const auto& w : writes) {
    if (!bus_.write_register(w.reg, w.value)) return ImuStatus::kNoAnswer;
  }
  for (const auto& w : writes) {
    std::uint8_t back = 0;
    if (!bus_.read_registers(w.reg, &back, 1)) return ImuStatus::kNoAnswer;
    if (back != w.value) return ImuStatus::kConfigMismatch;
  }
  bus_.delay_ms(reg::kStartupWaitMs);
  actual_rate_hz_ = actual;
  set_ready(true, gyro_lsb_per_dps(s_.gyro_range), accel_lsb_per_g(s_.accel_range));
  return ImuStatus::kOk;
}

bool Mpu6050::read_burst(RawInertial& raw, float& temperature_c) {
  std::uint8_t b[reg::kBurstLength];
  if (!bus_.read_registers(reg::kAccelXoutH, b, sizeof b)) return false;
  raw = parse_mpu6050_burst(b);
  temperature_c = raw.temperature / reg::kTempLsbPerDegC + reg::kTempOffsetDegC;
  return true;
}

}  // namespace swiftlet
