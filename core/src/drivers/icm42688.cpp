#include "swiftlet/drivers/icm42688.h"

#include <cmath>

#include "swiftlet/drivers/icm42688_registers.h"
#include "swiftlet/math/angle.h"

namespace swiftlet {

namespace reg = icm42688;

float gyro_lsb_per_dps(Icm42688GyroRange r) {
  switch (r) {
    case Icm42688GyroRange::k2000dps:
      return 16.4f;
    case Icm42688GyroRange::k1000dps:
      return 32.8f;
    case Icm42688GyroRange::k500dps:
      return 65.5f;
    case Icm42688GyroRange::k250dps:
      return 131.0f;
  }
  return 16.4f;
}

float accel_lsb_per_g(Icm42688AccelRange r) {
  switch (r) {
    case Icm42688AccelRange::k16g:
      return 2048.0f;
    case Icm42688AccelRange::k8g:
      return 4096.0f;
    case Icm42688AccelRange::k4g:
      return 8192.0f;
    case Icm42688AccelRange::k2g:
      return 16384.0f;
  }
  return 2048.0f;
}

RawInertial parse_icm42688_burst(const std::uint8_t b[14]) {
  RawInertial r;
  r.temperature = big_endian_word(b, 0);
  for (int i = 0; i < 3; ++i) r.accel[i] = big_endian_word(b, 2 + 2 * i);
  for (int i = 0; i < 3; ++i) r.gyro[i] = big_endian_word(b, 8 + 2 * i);
  return r;
}

Icm42688::Icm42688(hal::RegisterBus& bus, const hal::Clock& clock, const Icm42688Settings& settings)
    : RegisterImu(bus, clock, settings), s_(settings) {}

namespace {
// The ODR code for `hz` (within 0.5 %), 0 when the chip has no such rate.
std::uint8_t odr_code(float hz) {
  for (const reg::OdrCode& o : reg::kOdrCodes) {
    if (std::fabs(o.hz - hz) <= 0.005f * o.hz) return o.code;
  }
  return 0;
}
}  // namespace

bool sample_at_control_rate(Icm42688Settings& s, float rate_hz) {
  if (odr_code(rate_hz) == 0) return false;
  s.sample_rate_hz = rate_hz;
  return true;
}

ImuStatus Icm42688::init() {
  set_ready(false);
  if (!is_valid(s_.remap)) return ImuStatus::kConfigMismatch;
  if (!bus_.read_registers(reg::kWhoAmI, &identity_, 1)) return ImuStatus::kNoAnswer;
  if (identity_ != reg::kWhoAmIValue) return ImuStatus::kWrongIdentity;
  if (!bus_.write_register(reg::kDeviceConfig, reg::kSoftReset)) return ImuStatus::kNoAnswer;
  bus_.delay_ms(reg::kResetWaitMs);
  if (!bus_.write_register(reg::kRegBankSel, 0)) return ImuStatus::kNoAnswer;
  if (!bus_.write_register(reg::kPwrMgmt0, reg::kGyroAccelLowNoise)) return ImuStatus::kNoAnswer;
  bus_.delay_ms(reg::kModeWaitMs);
  const std::uint8_t odr = odr_code(s_.sample_rate_hz);
  if (odr == 0) return ImuStatus::kConfigMismatch;  // not one of the chip's rates
  const struct {
    std::uint8_t reg, value;
  } writes[] = {
      {reg::kGyroConfig0,
       static_cast<std::uint8_t>((static_cast<std::uint8_t>(s_.gyro_range) << 5) | odr)},
      {reg::kAccelConfig0,
       static_cast<std::uint8_t>((static_cast<std::uint8_t>(s_.accel_range) << 5) | odr)},
      {reg::kIntConfig, reg::kInt1PulsedPushPullActiveHigh},
      {reg::kIntConfig1, reg::kIntConfig1ForPins},
      {reg::kIntSource0, reg::kUiDataReadyInt1},
  };
  for (const auto& w : writes) {
    if (!bus_.write_register(w.reg, w.value)) return ImuStatus::kNoAnswer;
  }
  std::uint8_t back = 0;
  if (!bus_.read_registers(reg::kPwrMgmt0, &back, 1)) return ImuStatus::kNoAnswer;
  if (back != reg::kGyroAccelLowNoise) return ImuStatus::kConfigMismatch;
  for (const auto& w : writes) {
    if (!bus_.read_registers(w.reg, &back, 1)) return ImuStatus::kNoAnswer;
    if (back != w.value) return ImuStatus::kConfigMismatch;
  }
  bus_.delay_ms(reg::kStartupWaitMs);
  set_ready(true, gyro_lsb_per_dps(s_.gyro_range), accel_lsb_per_g(s_.accel_range));
  return ImuStatus::kOk;
}

bool Icm42688::read_burst(RawInertial& raw, float& temperature_c) {
  std::uint8_t b[reg::kBurstLength];
  if (!bus_.read_registers(reg::kTempData1, b, sizeof b)) return false;
  raw = parse_icm42688_burst(b);
  if (raw.gyro[0] == reg::kNoData && raw.accel[0] == reg::kNoData) return false;
  temperature_c = raw.temperature / reg::kTempLsbPerDegC + reg::kTempOffsetDegC;
  return true;
}

}  // namespace swiftlet
